// The compass search of optimizers.h, with a step down the measured slope when no axis step
// helps: in a narrow valley that does not run along an axis (a floor's stiffness against the
// mass that sinks into it) every axis step of the current size climbs the valley's wall, yet
// the ±step errors of that same sweep give the slope, and the slope points along the valley.
#include "ident/optimizers.h"

#include <algorithm>
#include <cmath>

namespace gs::ident {

namespace {

/// The errors of one sweep's axis probes, where they were made.
struct AxisProbes {
    std::vector<double> plus, minus;     // the errors (NaN: not probed)
    std::vector<double> plusAt, minusAt; // the coordinates probed
};

/// The slope from a stalled sweep's probes: central differences where both sides were probed,
/// one-sided ones at the box's edge.
std::vector<double> slopeOf(const AxisProbes& a, const std::vector<double>& x, double e0) {
    std::vector<double> g(x.size(), 0.0);
    for (size_t i = 0; i < x.size(); ++i) {
        const bool up = !std::isnan(a.plus[i]), down = !std::isnan(a.minus[i]);
        if (up && down)
            g[i] = (a.plus[i] - a.minus[i]) / (a.plusAt[i] - a.minusAt[i]);
        else if (up)
            g[i] = (a.plus[i] - e0) / (a.plusAt[i] - x[i]);
        else if (down)
            g[i] = (e0 - a.minus[i]) / (x[i] - a.minusAt[i]);
    }
    return g;
}

std::vector<double> along(const std::vector<double>& x, const std::vector<double>& direction,
                          double length) {
    std::vector<double> v = x;
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = std::clamp(v[i] + length * direction[i], 0.0, 1.0);
    return v;
}

} // namespace

SearchResult searchCompass(const ErrorFunction& error, const std::vector<double>& start,
                           double step, double minStep, int maxEvaluations) {
    SearchResult out;
    out.best = start;
    out.bestError = error(start);
    int used = 1;
    const size_t n = start.size();
    const auto tryPoint = [&](std::vector<double> v) {
        const double e = error(v);
        ++used;
        if (e < out.bestError) {
            out.best = std::move(v);
            out.bestError = e;
            return true;
        }
        return false;
    };
    while (step >= minStep && used < maxEvaluations) {
        bool moved = false;
        AxisProbes probes{std::vector<double>(n, NAN), std::vector<double>(n, NAN),
                          std::vector<double>(n, NAN), std::vector<double>(n, NAN)};
        for (size_t i = 0; i < n && used < maxEvaluations; ++i) {
            for (double sign : {1.0, -1.0}) {
                std::vector<double> v = out.best;
                v[i] = std::clamp(v[i] + sign * step, 0.0, 1.0);
                if (v[i] == out.best[i] || used >= maxEvaluations)
                    continue;
                const double e = error(v);
                ++used;
                (sign > 0 ? probes.plus : probes.minus)[i] = e;
                (sign > 0 ? probes.plusAt : probes.minusAt)[i] = v[i];
                if (e < out.bestError) {
                    out.best = std::move(v);
                    out.bestError = e;
                    moved = true;
                    break;
                }
            }
        }
        if (!moved && n > 1 && used < maxEvaluations) {
            // Down the slope: a step as long as the axis steps, doubled while it helps; if the
            // first one does not, a quarter of it once.
            std::vector<double> g = slopeOf(probes, out.best, out.bestError);
            double norm = 0;
            for (double gi : g)
                norm += gi * gi;
            norm = std::sqrt(norm);
            if (norm > 0 && std::isfinite(norm)) {
                for (double& gi : g)
                    gi = -gi / norm;
                const std::vector<double> from = out.best;
                double length = step;
                while (used < maxEvaluations) {
                    const std::vector<double> v = along(from, g, length);
                    if (v == out.best || !tryPoint(v))
                        break;
                    moved = true;
                    length *= 2;
                }
                if (!moved && used < maxEvaluations) {
                    const std::vector<double> v = along(from, g, step / 4);
                    if (v != out.best)
                        moved = tryPoint(v);
                }
            }
        }
        out.history.push_back(out.bestError);
        if (!moved)
            step /= 2;
    }
    return out;
}

} // namespace gs::ident
