#pragma once
// Statistics of residual and signal series, shared by the comparison, the diagnosis and the
// interval check. NaN-safe where a series may hold unmeasured samples.
#include <vector>

namespace gs::ident {

/// Mean of the finite values (0 when there are none).
double finiteMean(const std::vector<double>& v);
/// Σ r².
double sumSquares(const std::vector<double>& r);
/// Normalised cross-correlation r(τ) = Σ a(t+τ) b(t) / (N σa σb) over the finite values.
double crossCorrelation(const std::vector<double>& a, const std::vector<double>& b, int lag);
/// The lag-1 autocorrelation of a residual vector (0 for fewer than 3 residuals).
double lagOneAutocorrelation(const std::vector<double>& r);

} // namespace gs::ident
