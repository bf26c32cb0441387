#pragma once
// Whether the data pin down the parameters of a compass-searched fit (diagnose_fit.h). The
// Levenberg-Marquardt fits take an interval from the error's curvature (interval_check.h); a
// rough error (floor contacts) has no curvature worth the name, and a compass search that
// ends where it started says nothing about why: the start may be the minimum, or the error
// may not care. So each parameter's profile is probed: the others held at the fit, the
// parameter moved outwards on each side in the search's coordinates until the error rises
// past a tolerance. Where it stays within the tolerance as far as the probes reach on either
// side, the data leave the parameter undetermined: the fit's value is one of many that fit
// as well, and what the data do say is the interval.
#include "common/json_util.h"
#include "ident/optimizers.h"

#include <string>
#include <vector>

namespace gs::ident {

/// How far the probes go from the fit, in search coordinates (the compass search's first step,
/// then wider), and how much the error must rise, relative to the fit's, for a value to fit
/// worse: 1 % is a tenth of the gain a diagnosis asks of a candidate (kMinFitGain).
inline const std::vector<double> kProfileOffsets = {0.05, 0.15, 0.3};
constexpr double kProfileTolerance = 0.01;

struct CoordinateProfile {
    double lo = 0, hi = 0; // the farthest probes on each side within the tolerance (or the fit)
    bool closedBelow = false, closedAbove = false; // the error rose past it, or the fit is at
                                                   // that end of the box
    struct Probe {
        double at = 0, error = 0;
    };
    std::vector<Probe> probes;
    /// The coordinates this one trades off with: together they move along a direction in which
    /// the error rises by less than the tolerance over the first offset, though each alone
    /// would raise it more (a payload's mass against the trunk's).
    std::vector<size_t> tradesWith;
    bool determined() const { return closedBelow && closedAbove && tradesWith.empty(); }
};

/// The profile of each coordinate of `best` (in [0, 1]^p, with error `bestError`): at most
/// 2 · kProfileOffsets.size() errors per coordinate, fewer where the error rises early; then
/// one error per pair of the coordinates their own probes pin down (both moved by the first
/// offset), for the curvature of the error between them, whose flat directions are the
/// trade-offs.
std::vector<CoordinateProfile> profileCoordinates(const ErrorFunction& error,
                                                  const std::vector<double>& best, double bestError,
                                                  double tolerance = kProfileTolerance);

/// profileCoordinates() at `best`; should a probe fit better than `best` (a search that ran out
/// of budget on a slope stops short of its minimum), the fit moves to the lowest probe and is
/// profiled there, at most kSettleMoves times. Where no axis probe does, the quadratic model
/// of the error that the probes give is asked next: its Newton step, or half of it, where the
/// model curves up in every direction (one or two errors; a minimum between the probes, as
/// where a search stopped on its start grid). Then `best` is probed along the direction in
/// which the error's curvature is lowest (at most 2 · kProfileOffsets.size() errors). A lower
/// error there moves the fit the same way.
constexpr int kSettleMoves = 6;
struct SettledProfile {
    std::vector<double> best;
    double bestError = 0;
    int moves = 0;                 // how often a probe fitted better and `best` moved there
    bool movedByCurvature = false; // a move went to (or halfway to) the quadratic model's minimum
    bool movedAlongValley = false; // a move went along the direction of least curvature
    bool moved() const { return moves > 0; }
    std::vector<CoordinateProfile> coordinates;
};
SettledProfile profileAndSettle(const ErrorFunction& error, const std::vector<double>& best,
                                double bestError, double tolerance = kProfileTolerance);

/// A fitted parameter's profile in physical units.
struct ParameterProfile {
    std::string name;
    double value = 0; // at the fit
    double fitError = 0;
    double lo = 0, hi = 0;
    bool determined = true;
    std::vector<CoordinateProfile::Probe> probes; // physical value, error
    std::vector<std::string> tradesWith;          // the parameters it trades off with
};

/// [{parameter, value, fit_error, determined, interval: [lo, hi], probes: [[value, error], ...],
/// trades_with: [names]}]
Json profilesToJson(const std::vector<ParameterProfile>& profiles);

/// "" when every parameter is determined; else one sentence naming each undetermined one and
/// the values that fit as well as the fit's.
std::string undeterminedText(const std::vector<ParameterProfile>& profiles);

} // namespace gs::ident
