#include "ident/profile_check.h"
#include "ident/dataset_text.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <tuple>

namespace gs::ident {

namespace {

/// "2600", "0.0451": three significant figures, no exponent where the value is plain.
std::string threeFigures(double x) {
    if (x == 0 || !std::isfinite(x))
        return detail::formatValue(x);
    const double scale = std::pow(10.0, 2 - std::floor(std::log10(std::abs(x))));
    return detail::formatValue(std::round(x * scale) / scale);
}

/// The error past which a probe fits worse than the fit's `bestError`.
double riseLimit(double bestError, double tolerance) {
    return bestError + tolerance * std::abs(bestError);
}

/// The error of coordinate i's probe at `at`, NaN if it was not taken.
double probeAt(const CoordinateProfile& c, double at) {
    for (const auto& p : c.probes)
        if (p.at == at)
            return p.error;
    return std::nan("");
}

/// The curvature below which moving by the first offset raises the error by less than the
/// tolerance (½ λ h² ≤ tol · E): a flat direction.
double flatCurvature(double bestError, double tolerance) {
    const double h = kProfileOffsets.front();
    return 2 * tolerance * std::abs(bestError) / (h * h);
}

/// A step shorter than this (in search coordinates, a fifth of the compass search's last) is
/// rounding, not a move.
constexpr double kSmallestStep = 1e-3;

/// What the curvature at a fit says of the minimum near it.
struct LocalModel {
    std::vector<double> softest;    // the direction of least curvature (a unit vector), or empty
    std::vector<double> newtonStep; // to the minimum of the quadratic model, or empty
};

/// The step to the minimum of the quadratic model of the error that the first-offset probes
/// give at a fit: -H⁻¹ g, with `H` the curvature matrix and `g` the central differences over
/// the coordinates `closed`. Only over those probed on both sides (`twoSided`; one at the box's
/// end stays), only where the model curves up in every direction, and shortened so that no
/// coordinate moves by more than the second offset, about as far as the probes say anything.
/// Over all `size` coordinates; empty where there is no such step.
std::vector<double> newtonStep(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                               const std::vector<bool>& twoSided, const std::vector<size_t>& closed,
                               size_t size, double bestError, double tolerance) {
    std::vector<long> rows; // of H and g
    for (size_t a = 0; a < closed.size(); ++a)
        if (twoSided[a])
            rows.push_back(static_cast<long>(a));
    const auto m = static_cast<long>(rows.size());
    if (m == 0)
        return {};
    const Eigen::MatrixXd Hs = H(rows, rows);
    const Eigen::VectorXd gs = g(rows);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Hs);
    if (eigen.eigenvalues()(0) <= flatCurvature(bestError, tolerance))
        return {}; // flat or saddle-shaped: a quadratic model has no minimum to trust
    const Eigen::VectorXd s =
        -eigen.eigenvectors() *
        (eigen.eigenvectors().transpose() * gs).cwiseQuotient(eigen.eigenvalues());
    const double longest = s.cwiseAbs().maxCoeff();
    if (!(longest >= kSmallestStep))
        return {}; // at the model's minimum already
    const double scale = std::min(1.0, kProfileOffsets[1] / longest);
    std::vector<double> step(size, 0.0);
    for (long r = 0; r < m; ++r)
        step[closed[static_cast<size_t>(rows[static_cast<size_t>(r)])]] = scale * s(r);
    return step;
}

/// The curvature matrix of the error at `best` between the coordinates each determined by its
/// own probes, from the first-offset probes (diagonal) and one error per pair (off-diagonal),
/// and its flat directions: where moving by the first offset raises the error by less than the
/// tolerance. Each coordinate that takes a real part (|v_i| > 0.3) in a flat direction trades
/// off with the others there. (A coordinate flat on its own is undetermined already, and left
/// out: it would mix into every flat direction.)
/// `local`, if given, receives what the curvature says of where the minimum lies: the direction
/// in which it is lowest, and the Newton step.
void findTradeOffs(const ErrorFunction& error, const std::vector<double>& best, double bestError,
                   double tolerance, std::vector<CoordinateProfile>& out, LocalModel* local) {
    std::vector<size_t> closed;
    for (size_t i = 0; i < out.size(); ++i)
        if (out[i].closedBelow && out[i].closedAbove)
            closed.push_back(i);
    const size_t n = closed.size();
    if (n == 0)
        return;
    const double h = kProfileOffsets.front();
    std::vector<double> side(n), along(n); // the side probed for the pairs, and its error
    std::vector<bool> twoSided(n);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(static_cast<long>(n), static_cast<long>(n));
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<long>(n)); // where twoSided
    for (size_t a = 0; a < n; ++a) {
        const size_t i = closed[a];
        const double up = probeAt(out[i], best[i] + h), down = probeAt(out[i], best[i] - h);
        side[a] = !std::isnan(up) ? 1.0 : -1.0;
        along[a] = side[a] > 0 ? up : down;
        if (std::isnan(along[a])) // the fit at the box's end on both sides: nothing to trade
            return;
        twoSided[a] = !std::isnan(up) && !std::isnan(down);
        const auto aa = static_cast<long>(a);
        H(aa, aa) = twoSided[a] ? (up + down - 2 * bestError) / (h * h)
                                : 2 * (along[a] - bestError) / (h * h);
        if (twoSided[a])
            g(aa) = (up - down) / (2 * h);
    }
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b) {
            std::vector<double> v = best;
            v[closed[a]] += side[a] * h;
            v[closed[b]] += side[b] * h;
            const double both = error(v);
            const double hab =
                (both - along[a] - along[b] + bestError) / (side[a] * side[b] * h * h);
            H(static_cast<long>(a), static_cast<long>(b)) = hab;
            H(static_cast<long>(b), static_cast<long>(a)) = hab;
        }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(H);
    if (local) {
        local->newtonStep = newtonStep(H, g, twoSided, closed, best.size(), bestError, tolerance);
        if (n >= 2) { // along one axis, its own probes are the valley's; eigenvalues ascend
            local->softest.assign(best.size(), 0.0);
            for (size_t a = 0; a < n; ++a)
                local->softest[closed[a]] = eigen.eigenvectors()(static_cast<long>(a), 0);
        }
    }
    const double flat = flatCurvature(bestError, tolerance);
    for (long k = 0; k < static_cast<long>(n); ++k) {
        if (eigen.eigenvalues()(k) > flat)
            continue;
        std::vector<size_t> part;
        for (size_t a = 0; a < n; ++a)
            if (std::abs(eigen.eigenvectors()(static_cast<long>(a), k)) > 0.3)
                part.push_back(closed[a]);
        for (size_t i : part)
            for (size_t j : part)
                if (i != j && std::find(out[i].tradesWith.begin(), out[i].tradesWith.end(), j) ==
                                  out[i].tradesWith.end())
                    out[i].tradesWith.push_back(j);
    }
    for (auto& c : out)
        std::sort(c.tradesWith.begin(), c.tradesWith.end());
}

std::vector<CoordinateProfile> profileAndCurvature(const ErrorFunction& error,
                                                   const std::vector<double>& best,
                                                   double bestError, double tolerance,
                                                   LocalModel* local) {
    const double limit = riseLimit(bestError, tolerance);
    std::vector<CoordinateProfile> out(best.size());
    for (size_t i = 0; i < best.size(); ++i) {
        CoordinateProfile& c = out[i];
        c.lo = c.hi = best[i];
        for (double sign : {-1.0, 1.0}) {
            const double end = sign < 0 ? 0.0 : 1.0;
            bool closed = best[i] == end;
            for (size_t k = 0; k < kProfileOffsets.size() && !closed; ++k) {
                std::vector<double> v = best;
                v[i] = std::clamp(best[i] + sign * kProfileOffsets[k], 0.0, 1.0);
                const double e = error(v);
                c.probes.push_back({v[i], e});
                if (e > limit)
                    closed = true;
                else
                    (sign < 0 ? c.lo : c.hi) = v[i];
                if (v[i] == end)
                    break; // the box ends here: the data allow its end, or they rose before it
            }
            (sign < 0 ? c.closedBelow : c.closedAbove) = closed;
        }
        std::sort(c.probes.begin(), c.probes.end(),
                  [](const auto& a, const auto& b) { return a.at < b.at; });
    }
    findTradeOffs(error, best, bestError, tolerance, out, local);
    return out;
}

/// The probes of `best` along `direction` (a unit vector) at ± kProfileOffsets, each side
/// until the error rises past the tolerance or the box ends; the lowest, if below bestError.
std::optional<std::pair<std::vector<double>, double>>
lowerAlong(const ErrorFunction& error, const std::vector<double>& best, double bestError,
           const std::vector<double>& direction, double tolerance) {
    const double limit = riseLimit(bestError, tolerance);
    std::optional<std::pair<std::vector<double>, double>> lowest;
    for (double sign : {-1.0, 1.0})
        for (double offset : kProfileOffsets) {
            std::vector<double> v = best;
            bool inside = true;
            for (size_t i = 0; i < v.size(); ++i) {
                v[i] += sign * offset * direction[i];
                inside = inside && v[i] >= 0 && v[i] <= 1;
            }
            if (!inside)
                break;
            const double e = error(v);
            if (e < (lowest ? lowest->second : bestError))
                lowest = {v, e};
            if (e > limit)
                break;
        }
    return lowest;
}

} // namespace

std::vector<CoordinateProfile> profileCoordinates(const ErrorFunction& error,
                                                  const std::vector<double>& best, double bestError,
                                                  double tolerance) {
    return profileAndCurvature(error, best, bestError, tolerance, nullptr);
}

SettledProfile profileAndSettle(const ErrorFunction& error, const std::vector<double>& best,
                                double bestError, double tolerance) {
    LocalModel local;
    SettledProfile out{best,  bestError,
                       0,     false,
                       false, profileAndCurvature(error, best, bestError, tolerance, &local)};
    while (out.moves < kSettleMoves) {
        std::vector<double> lowest = out.best;
        double lowestError = out.bestError;
        for (size_t i = 0; i < out.coordinates.size(); ++i)
            for (const auto& probe : out.coordinates[i].probes)
                if (probe.error < lowestError) {
                    lowest = out.best;
                    lowest[i] = probe.at;
                    lowestError = probe.error;
                }
        // Where every probe rises, the minimum may still lie between them (a search that
        // stopped on its start grid, its steps never halved): the quadratic model's step, or
        // half of it, goes there.
        bool byCurvature = false;
        if (lowestError >= out.bestError && !local.newtonStep.empty())
            for (double fraction : {1.0, 0.5}) {
                std::vector<double> v = out.best;
                for (size_t i = 0; i < v.size(); ++i)
                    v[i] = std::clamp(v[i] + fraction * local.newtonStep[i], 0.0, 1.0);
                const double e = error(v);
                if (e < lowestError) {
                    lowest = v;
                    lowestError = e;
                    byCurvature = true;
                    break;
                }
            }
        // A search along the axes stalls in a narrow valley that runs across them (a softer
        // floor under a lighter robot sinks as far): the valley's floor may fall away along the
        // direction of least curvature though every axis probe rises.
        bool alongValley = false;
        if (lowestError >= out.bestError && !local.softest.empty())
            if (const auto along =
                    lowerAlong(error, out.best, out.bestError, local.softest, tolerance)) {
                std::tie(lowest, lowestError) = *along;
                alongValley = true;
            }
        if (lowestError >= out.bestError)
            break;
        out.best = lowest;
        out.bestError = lowestError;
        ++out.moves;
        out.movedByCurvature = out.movedByCurvature || byCurvature;
        out.movedAlongValley = out.movedAlongValley || alongValley;
        local = {};
        out.coordinates = profileAndCurvature(error, lowest, lowestError, tolerance, &local);
    }
    return out;
}

Json profilesToJson(const std::vector<ParameterProfile>& profiles) {
    Json out = Json::array();
    for (const ParameterProfile& p : profiles) {
        Json probes = Json::array();
        for (const auto& q : p.probes)
            probes.push_back({q.at, q.error});
        out.push_back({{"parameter", p.name},
                       {"value", p.value},
                       {"fit_error", p.fitError},
                       {"determined", p.determined},
                       {"interval", {p.lo, p.hi}},
                       {"probes", probes},
                       {"trades_with", p.tradesWith}});
    }
    return out;
}

std::string undeterminedText(const std::vector<ParameterProfile>& profiles) {
    std::ostringstream s;
    int n = 0;
    for (const ParameterProfile& p : profiles) {
        if (p.determined)
            continue;
        s << (n++ ? "; " : "The data do not pin down ") << p.name << " (";
        if (p.tradesWith.empty()) {
            s << "every value from " << threeFigures(p.lo) << " to " << threeFigures(p.hi)
              << " fits within " << 100 * kProfileTolerance << " % of the fit's error";
        } else {
            s << "it trades off with";
            for (size_t k = 0; k < p.tradesWith.size(); ++k)
                s << (k ? ", " : " ") << p.tradesWith[k];
            s << ": moved together they fit within " << 100 * kProfileTolerance
              << " % of the fit's error";
        }
        s << "; the model keeps " << threeFigures(p.value) << ")";
    }
    if (n)
        s << ". Read such a value as a choice, not an estimate.";
    return s.str();
}

} // namespace gs::ident
