#include "ident/interval_check.h"
#include "ident/residual_stats.h"

#include <algorithm>
#include <cmath>

namespace gs::ident {

namespace {

constexpr double kZ = 1.96;      // 95 %
constexpr double kTolerance = 3; // the rise at the ends against the Jacobian's prediction
constexpr double kMaxInflation = 1e4;

// Problem 3 of the header for parameter i with half-width delta (normalised units).
std::string quadraticProblem(const Objective& f, const std::vector<double>& best, size_t i,
                             double delta, double s0, double columnNorm2) {
    std::vector<double> lo = best, hi = best;
    lo[i] -= delta;
    hi[i] += delta;
    const double sLo = sumSquares(f.residuals(lo)), sHi = sumSquares(f.residuals(hi));
    if (!std::isfinite(sLo) || !std::isfinite(sHi))
        return "the model fails at an end of the interval";
    if (sLo < s0 || sHi < s0)
        return "the error falls towards an end of the interval: the fit is not at its minimum "
               "along this parameter";
    const double rise = 0.5 * (sLo + sHi) - s0;
    const double predicted = delta * delta * columnNorm2;
    if (!(predicted > 0) || rise > kTolerance * predicted || rise < predicted / kTolerance)
        return "the error over the interval is not the smooth bowl its curvature describes "
               "(it rises " +
               std::to_string(rise / std::max(predicted, 1e-300)) + " times the predicted amount)";
    return {};
}

} // namespace

std::vector<IntervalVerdict> checkIntervals(const Objective& f, const std::vector<double>& best,
                                            const RefineResult& refined) {
    const size_t p = f.dimension();
    std::vector<IntervalVerdict> out(p);
    const std::vector<double> r0 = f.residuals(best);
    const double s0 = sumSquares(r0);
    const double rho = lagOneAutocorrelation(r0);
    const double inflation = rho > 0 ? std::min(kMaxInflation, (1 + rho) / (1 - rho)) : 1.0;
    for (size_t i = 0; i < p; ++i) {
        IntervalVerdict& v = out[i];
        v.sd = i < refined.stddev.size() ? refined.stddev[i] * std::sqrt(inflation) : NAN;
        if (!std::isfinite(v.sd)) {
            v.problem = "the data do not determine it (a flat direction of the error)";
            continue;
        }
        const double delta = kZ * v.sd;
        if (best[i] - delta < 0 || best[i] + delta > 1) {
            v.problem = "the interval reaches the parameter's bound, where the curvature says "
                        "nothing about the error beyond it";
            continue;
        }
        if (i >= refined.columnNorm2.size()) {
            v.problem = "no Jacobian to check the interval against";
            continue;
        }
        v.problem = quadraticProblem(f, best, i, delta, s0, refined.columnNorm2[i]);
    }
    return out;
}

} // namespace gs::ident
