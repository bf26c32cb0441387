#include "ident/identify.h"
#include "common/error.h"
#include "common/parallel.h"
#include "ident/compare.h"
#include "ident/interval_check.h"
#include "ident/paper_search.h"
#include "ident/table1.h"
#include "sim/parameters.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace gs::ident {

namespace {

double endDistance(const std::map<std::string, std::vector<double>>& cols) {
    auto x = cols.find("trunk_x"), y = cols.find("trunk_y");
    if (x == cols.end() || y == cols.end() || x->second.empty())
        return 0;
    return std::hypot(x->second.back(), y->second.back());
}

double displacement(const Experiment& e, const std::map<std::string, std::vector<double>>& cols) {
    double d2 = 0;
    for (const auto& ch : e.channels) {
        auto it = cols.find(ch);
        if (it == cols.end() || it->second.empty())
            continue;
        double first = NAN, last = NAN;
        for (double v : it->second)
            if (std::isfinite(v)) {
                if (!std::isfinite(first))
                    first = v;
                last = v;
            }
        if (std::isfinite(first))
            d2 += (last - first) * (last - first);
    }
    return std::sqrt(d2);
}

/// Paper-style staged search-space reduction: parameters whose best solutions agree
/// (converged fast) get their bounds narrowed around the best value.
void narrowBounds(Objective& f, double keepShare = 0.2) {
    auto log = f.log();
    if (log.size() < 8)
        return;
    std::sort(log.begin(), log.end(),
              [](const auto& a, const auto& b) { return a.error < b.error; });
    const size_t keep = std::max<size_t>(3, static_cast<size_t>(log.size() * keepShare));
    for (size_t i = 0; i < f.dimension(); ++i) {
        double lo = 1, hi = 0;
        for (size_t k = 0; k < keep; ++k) {
            lo = std::min(lo, log[k].u[i]);
            hi = std::max(hi, log[k].u[i]);
        }
        if (hi - lo < 0.25) {
            const double c = log[0].u[i];
            const double half = std::max(0.05, hi - lo);
            const Bounds old = f.bounds()[i];
            const double a = f.physical(i, c - half), b = f.physical(i, c + half);
            f.setBounds(i, {std::max(old.lo, a), std::min(old.hi, b)});
        }
    }
}

} // namespace

std::vector<TableRow> makeTable(const Dataset& data, const sim::SimModel& before,
                                const sim::SimModel& after, int threads) {
    CompareOptions o;
    o.threads = threads;
    o.worstWindows = 0;
    const ComparisonResult a = compareModel(before, data, o);
    const ComparisonResult b = compareModel(after, data, o);
    std::vector<TableRow> rows;
    for (size_t i = 0; i < data.experiments.size(); ++i) {
        const Experiment& e = data.experiments[i];
        TableRow row;
        row.id = e.id;
        row.errorBefore = a.experiments[i].error;
        row.errorAfter = b.experiments[i].error;
        row.gait = isGaitExperiment(e);
        row.heldOut = e.weight == 0;
        row.speedMeasured_mps = row.gait ? forwardSpeed(e.table.t_s, e.table.measured) : NAN;
        row.speedBefore_mps =
            row.gait ? forwardSpeed(a.replays[i].t_s, a.replays[i].simulated) : NAN;
        row.speedAfter_mps =
            row.gait ? forwardSpeed(b.replays[i].t_s, b.replays[i].simulated) : NAN;
        if (e.score == Score::EndPosition) {
            row.quantity = "distance covered (m)";
            row.measured = endDistance(e.table.measured);
            row.simulatedBefore = endDistance(a.replays[i].simulated);
            row.simulatedAfter = endDistance(b.replays[i].simulated);
            const double ref = std::max(row.measured, 1e-6);
            row.errorPercentBefore = 100 * row.errorBefore / ref;
            row.errorPercentAfter = 100 * row.errorAfter / ref;
        } else {
            row.quantity = "displacement of the scored point (m)";
            row.measured = displacement(e, e.table.measured);
            row.simulatedBefore = displacement(e, a.replays[i].simulated);
            row.simulatedAfter = displacement(e, b.replays[i].simulated);
            const double ref = std::max(row.measured, 1e-6);
            row.errorPercentBefore = 100 * a.experiments[i].rmsDistance / ref;
            row.errorPercentAfter = 100 * b.experiments[i].rmsDistance / ref;
        }
        rows.push_back(row);
    }
    return rows;
}

namespace {

// The parameters' values with 95 % intervals from the refinement's curvature, checked
// (interval_check.h): a parameter is identifiable only if its interval can be trusted and is
// narrow; otherwise a warning says why.
std::vector<ParameterEstimate> estimates(const Objective& f, const std::vector<std::string>& names,
                                         const sim::SimModel& start,
                                         const std::vector<double>& best,
                                         const std::vector<IntervalVerdict>& verdicts,
                                         std::vector<std::string>& warnings) {
    std::vector<ParameterEstimate> out;
    for (size_t i = 0; i < f.dimension(); ++i) {
        const sim::ParameterInfo& info = sim::parameterInfo(names[i]);
        ParameterEstimate p;
        p.name = names[i];
        p.unit = info.unit;
        p.initial = sim::getParameter(start, names[i]);
        p.value = f.physical(i, best[i]);
        const double range = f.bounds()[i].hi - f.bounds()[i].lo;
        const double sd = i < verdicts.size() ? verdicts[i].sd * range : NAN;
        std::string why = i < verdicts.size() ? verdicts[i].problem : "not refined";
        if (std::isfinite(sd)) {
            p.ciLow = std::max(info.min, p.value - 1.96 * sd);
            p.ciHigh = std::min(info.max, p.value + 1.96 * sd);
            const double scale = std::max(std::abs(p.value), 0.05 * (info.max - info.min));
            if (why.empty() && !(1.96 * sd < 0.1 * scale))
                why = "the interval is wide";
        } else {
            p.ciLow = info.min;
            p.ciHigh = info.max;
        }
        p.identifiable = why.empty();
        p.problem = why;
        if (!p.identifiable)
            warnings.push_back(p.name + ": the data cannot pin this parameter down (" + why +
                               "; 95 % interval " + std::to_string(p.ciLow) + " .. " +
                               std::to_string(p.ciHigh) + " " + p.unit + ")");
        out.push_back(p);
    }
    return out;
}

// The global search (CMA-ES or the paper's EA), staged as the paper's: half the budget over
// the full box, then the other half in the narrowed box. Moves `best` and `bestError`.
void globalSearch(Objective& f, const IdentifyOptions& opt, std::vector<double>& best,
                  double& bestError, IdentifyResult& r) {
    auto track = [&](const SearchResult& s) {
        r.history.insert(r.history.end(), s.history.begin(), s.history.end());
        if (s.bestError < bestError) {
            bestError = s.bestError;
            best = s.best;
        }
        r.cancelled = r.cancelled || s.cancelled;
    };
    auto search = [&](int budget, uint64_t seed) {
        return opt.optimizer == Optimizer::EA ? searchEA(f, best, budget, 40, seed, opt.progress)
                                              : searchCMAES(f, best, budget, seed, opt.progress);
    };
    if (opt.maxEvaluations <= 0)
        return;
    if (opt.optimizer == Optimizer::Paper) {
        const SearchResult s = paperSearch(f, best, opt.maxEvaluations, opt.seed, opt.progress);
        r.history.insert(r.history.end(), s.history.begin(), s.history.end());
        r.cancelled = s.cancelled;
        best = s.best; // in the narrowed box's normalisation, never worse than the start
        bestError = std::min(bestError, s.bestError);
        return;
    }
    if (!opt.staged) {
        track(search(opt.maxEvaluations, opt.seed));
        return;
    }
    track(search(opt.maxEvaluations / 2, opt.seed));
    if (r.cancelled)
        return;
    // the new box changes the normalisation: carry the best point across
    std::vector<double> physicalBest;
    for (size_t i = 0; i < f.dimension(); ++i)
        physicalBest.push_back(f.physical(i, best[i]));
    narrowBounds(f);
    for (size_t i = 0; i < f.dimension(); ++i)
        best[i] = f.normalised(i, physicalBest[i]);
    track(search(opt.maxEvaluations - opt.maxEvaluations / 2, opt.seed + 1));
}

} // namespace

namespace {

// The caller's progress with the share of the job done: simulations run against those
// planned (the global search's budget, then p + 2 per refinement iteration and the
// covariance's Jacobian), so that a progress bar moves through the refinement too.
ProgressCallback withFraction(const IdentifyOptions& opt, const Objective& f) {
    if (!opt.progress)
        return {};
    const int p = static_cast<int>(f.dimension());
    // an iteration: the Jacobian (p + 1) and the trial step; then the covariance's Jacobian
    const int refine = opt.refineIterations > 0 ? (opt.refineIterations + 1) * (p + 2) : 0;
    const double planned = std::max(1, std::max(0, opt.maxEvaluations) + refine + 1);
    const ProgressCallback& caller = opt.progress;
    return [&caller, planned](Progress s) {
        s.total = static_cast<int64_t>(planned);
        s.fraction = std::min(0.99, static_cast<double>(s.done) / planned);
        return caller(s);
    };
}

} // namespace

IdentifyResult identify(const sim::SimModel& start, const Dataset& data,
                        const IdentifyOptions& options) {
    requireSimulatedSetups(data);
    const auto t0 = std::chrono::steady_clock::now();
    IdentifyResult r;
    std::vector<std::string> names =
        options.parameters.empty() ? sim::freeParameterNames(start) : options.parameters;
    Objective f(start, data, names, fitExperiments(data, options.experiments), options.threads);
    if (f.experiments().empty())
        throwInputError(data.folder, "experiments", "no experiment to fit (all weights are 0?)");
    IdentifyOptions opt = options;
    opt.progress = withFraction(options, f);
    const std::vector<double> u0 = f.normalisedStart();
    r.errorBefore = f.error(u0);
    r.history.push_back(r.errorBefore);
    std::vector<double> best = u0;
    double bestError = r.errorBefore;
    const std::vector<Bounds> box = f.bounds();
    globalSearch(f, opt, best, bestError, r);
    // The narrowed box is a device of the global search: the refinement and the intervals
    // work in the parameters' own bounds (an estimate pinned at a narrowed bound got an
    // interval that excluded the truth beyond it).
    for (size_t i = 0; i < f.dimension(); ++i) {
        const double value = f.physical(i, best[i]);
        f.setBounds(i, box[i]);
        best[i] = f.normalised(i, value);
    }
    RefineResult refined;
    if (!r.cancelled && opt.refineIterations > 0) {
        refined = refineLM(f, best, opt.refineIterations, opt.progress);
        r.cancelled = refined.cancelled;
        if (!refined.bestVisited.empty() && refined.bestVisitedError < bestError) {
            bestError = refined.bestVisitedError;
            best = refined.bestVisited;
        }
        r.history.push_back(bestError);
    }
    r.errorAfter = bestError;
    r.model = f.modelAt(best);
    std::vector<IntervalVerdict> verdicts;
    if (!r.cancelled && opt.refineIterations > 0)
        verdicts = checkIntervals(f, best, refined);
    r.parameters = estimates(f, names, start, best, verdicts, r.warnings);
    const auto held = heldOutExperiments(data);
    if (!held.empty()) {
        auto sum = [&](const sim::SimModel& m) {
            double s = 0;
            for (const auto& sc : scoreModel(m, data, held, opt.threads))
                s += sc.error;
            return s;
        };
        r.heldOutBefore = sum(start);
        r.heldOutAfter = sum(r.model);
    }
    r.table = makeTable(data, start, r.model, opt.threads);
    r.evaluations = f.evaluations();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

Json identifyToJson(const IdentifyResult& r) {
    Json params = Json::object();
    for (const auto& p : r.parameters)
        params[p.name] = {{"value", p.value},    {"initial", p.initial},
                          {"ci_low", p.ciLow},   {"ci_high", p.ciHigh},
                          {"unit", p.unit},      {"identifiable", p.identifiable},
                          {"problem", p.problem}};
    Json table = Json::array();
    for (const auto& t : r.table)
        table.push_back({{"id", t.id},
                         {"quantity", t.quantity},
                         {"measured", t.measured},
                         {"simulated_before", t.simulatedBefore},
                         {"simulated_after", t.simulatedAfter},
                         {"error_before", t.errorBefore},
                         {"error_after", t.errorAfter},
                         {"error_percent_before", t.errorPercentBefore},
                         {"error_percent_after", t.errorPercentAfter},
                         {"gait", t.gait},
                         {"speed_measured_mps", t.speedMeasured_mps},
                         {"speed_before_mps", t.speedBefore_mps},
                         {"speed_after_mps", t.speedAfter_mps}});
    return {{"error_before", r.errorBefore},
            {"error_after", r.errorAfter},
            {"heldout_before", r.heldOutBefore},
            {"heldout_after", r.heldOutAfter},
            {"parameters", params},
            {"table", table},
            {"history", r.history},
            {"evaluations", r.evaluations},
            {"wall_s", r.wall_s},
            {"cancelled", r.cancelled},
            {"warnings", r.warnings}};
}

} // namespace gs::ident
