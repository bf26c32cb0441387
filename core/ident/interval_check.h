#pragma once
// Whether the 95 % intervals of an identification can be trusted (identify.h). The curvature
// of the error at the fit gives an interval that covers the truth only if
//  1. the residuals are independent: they are not where the model misses an effect, so the
//     variance is inflated by (1 + ρ) / (1 − ρ), ρ the lag-1 autocorrelation of the
//     residuals (the effective number of independent residuals);
//  2. the interval stays inside the parameter's bounds: at a bound the curvature says
//     nothing about the error beyond it;
//  3. the quadratic model the curvature stands for holds over the interval: both ends of
//     each interval are simulated, the sum of squares must rise at both ends, and its mean
//     rise must be what the Jacobian predicts (δ² ‖J_i‖²) within a factor of three. A rough
//     error (end positions on the floor react chaotically to a small change) fails this:
//     its finite-difference Jacobian is large and the interval falsely narrow.
// A parameter is identifiable only if its interval passes and is narrow.
#include "ident/objective.h"
#include "ident/optimizers.h"

#include <string>
#include <vector>

namespace gs::ident {

struct IntervalVerdict {
    double sd = 0;       // standard deviation in normalised units, inflated (NaN: undetermined)
    std::string problem; // why the interval cannot be trusted ("" if it can)
};

/// The verdict for every parameter of `f` at `best` (2 simulations of the fit set per
/// parameter with a determined interval).
std::vector<IntervalVerdict> checkIntervals(const Objective& f, const std::vector<double>& best,
                                            const RefineResult& refined);

} // namespace gs::ident
