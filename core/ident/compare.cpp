#include "ident/compare.h"
#include "ident/residual_stats.h"
#include "sim/model.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <numeric>
#include <sstream>

namespace gs::ident {

namespace {

std::vector<int> movingJoints(const Experiment& e) {
    std::vector<int> out;
    for (int j = 0; j < robot::kJoints; ++j)
        for (size_t i = 1; i < e.table.refs_deg.size(); ++i)
            if (e.table.refs_deg[i][j] != e.table.refs_deg[0][j]) {
                out.push_back(j);
                break;
            }
    return out;
}

std::string joinNames(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + v[i];
    return s;
}

} // namespace

std::vector<ResidualTest> residualTests(const Experiment& e, const ExperimentReplay& r,
                                        int maxLag) {
    std::vector<ResidualTest> out;
    const std::vector<int> moving = movingJoints(e);
    // Inputs: the summed magnitude of the command changes and of the moving joints' speeds.
    const size_t n = e.table.rows();
    std::vector<double> command(n, 0.0), velocity(n, 0.0);
    for (size_t i = 1; i < n; ++i)
        for (int j : moving)
            command[i] += std::abs(e.table.refs_deg[i][j] - e.table.refs_deg[i - 1][j]);
    for (size_t i = 0; i < n && i < r.context.qdot_deg_s.size(); ++i)
        for (int j : moving)
            velocity[i] += std::abs(r.context.qdot_deg_s[i][j]);
    for (const auto& channel : e.channels) {
        const std::vector<double> res = residualSeries(e, r, channel);
        ResidualTest t;
        t.experiment = e.id;
        t.channel = channel;
        t.samples = static_cast<int>(
            std::count_if(res.begin(), res.end(), [](double v) { return std::isfinite(v); }));
        if (t.samples < 10)
            continue;
        t.maxLag = std::min(maxLag, t.samples / 4);
        t.band = 1.96 / std::sqrt(static_cast<double>(t.samples));
        for (int lag = 1; lag <= t.maxLag; ++lag) {
            const double rho = crossCorrelation(res, res, lag);
            t.autocorrelation.push_back(rho);
            t.autocorrelationOutside += std::abs(rho) > t.band;
        }
        // 95 % of the lags of a white residual fall inside the band.
        t.white = t.autocorrelationOutside <= std::max(1, t.maxLag / 20);
        // Cross-correlations: Bonferroni over the lags so that a white residual passes.
        const double crossBand = 3.0 / std::sqrt(static_cast<double>(t.samples));
        for (int lag = 0; lag <= t.maxLag; ++lag) {
            const double rc = std::abs(crossCorrelation(res, command, lag));
            const double rv = std::abs(crossCorrelation(res, velocity, lag));
            if (rc > t.maxCrossCommand) {
                t.maxCrossCommand = rc;
                t.maxCrossCommandLag = lag;
            }
            if (rv > t.maxCrossVelocity) {
                t.maxCrossVelocity = rv;
                t.maxCrossVelocityLag = lag;
            }
        }
        t.uncorrelated = t.maxCrossCommand < crossBand && t.maxCrossVelocity < crossBand;
        out.push_back(std::move(t));
    }
    return out;
}

namespace {

// The residual to localise: the scored distance for trajectories; for end-position
// experiments (one number) the joint-angle residual over time shows where it builds up.
std::vector<double> localisableResidual(const Experiment& e, const ExperimentReplay& r,
                                        const ExperimentScore& s, size_t n, std::string* channel) {
    *channel = "scored";
    if (e.score != Score::EndPosition)
        return s.distance;
    *channel = "joint angles";
    std::vector<double> series(n, std::numeric_limits<double>::quiet_NaN());
    for (int j = 0; j < robot::kJoints; ++j) {
        const auto res = residualSeries(e, r, angleColumnName(j));
        for (size_t i = 0; i < n; ++i)
            if (std::isfinite(res[i]))
                series[i] = (std::isfinite(series[i]) ? series[i] : 0.0) + res[i] * res[i];
    }
    for (double& v : series)
        if (std::isfinite(v))
            v = std::sqrt(v);
    return series;
}

// What the simulated robot was doing in samples [first, first + w): joints reversing,
// moving, at the torque limit or loaded, and the feet down; and the sentence saying so.
void describeActivity(const Experiment& e, const ExperimentReplay& r, const sim::SimModel& model,
                      size_t first, size_t w, WorstWindow& ww) {
    for (int j = 0; j < robot::kJoints; ++j) {
        double speed = 0, load = 0, peak = 0;
        bool positive = false, negative = false;
        for (size_t k = first; k < first + w && k < r.context.qdot_deg_s.size(); ++k) {
            const double v = r.context.qdot_deg_s[k][j];
            speed += std::abs(v);
            positive = positive || v > 10;
            negative = negative || v < -10;
            load += std::abs(r.context.torque_nm[k][j]);
            peak = std::max(peak, std::abs(r.context.torque_nm[k][j]));
        }
        speed /= static_cast<double>(w);
        load /= static_cast<double>(w);
        const std::string name = sim::jointName(j);
        const double limit = model.robot.servo.torque_limit_nm;
        if (positive && negative)
            ww.reversing.push_back(name);
        else if (speed > 20)
            ww.moving.push_back(name);
        if (peak >= 0.97 * limit)
            ww.saturated.push_back(name);
        else if (load > 0.5 * limit)
            ww.loaded.push_back(name);
    }
    if (e.setup == Setup::Floor)
        for (int leg = 0; leg < robot::kLegs; ++leg) {
            int on = 0;
            for (size_t k = first; k < first + w && k < r.context.footContact.size(); ++k)
                on += r.context.footContact[k][leg];
            if (2 * on >= static_cast<int>(w))
                ww.feetInContact.push_back(leg + 1);
        }
    std::ostringstream a;
    a.precision(3);
    a << e.id << " " << ww.t0_s << "-" << ww.t1_s << " s: ";
    std::vector<std::string> parts;
    if (!ww.reversing.empty())
        parts.push_back("reversing " + joinNames(ww.reversing));
    if (!ww.moving.empty())
        parts.push_back("moving " + joinNames(ww.moving));
    if (!ww.saturated.empty())
        parts.push_back("at the torque limit " + joinNames(ww.saturated));
    if (!ww.loaded.empty())
        parts.push_back("loaded " + joinNames(ww.loaded));
    if (parts.empty())
        parts.push_back("joints at rest");
    a << joinNames(parts);
    if (e.setup == Setup::Floor) {
        a << "; feet down:";
        for (int f : ww.feetInContact)
            a << " " << f;
    }
    ww.activity = a.str();
}

// Start indices of the `count` non-overlapping windows of w samples with the largest sums.
std::vector<size_t> largestWindows(const std::vector<double>& windowSum, size_t n, size_t w,
                                   int count) {
    std::vector<size_t> out;
    std::vector<bool> taken(n, false);
    for (int c = 0; c < count; ++c) {
        size_t best = SIZE_MAX;
        for (size_t i = 0; i + w <= n; ++i) {
            bool free = true;
            for (size_t k = i; k < i + w && free; ++k)
                free = !taken[k];
            if (free && (best == SIZE_MAX || windowSum[i] > windowSum[best]))
                best = i;
        }
        if (best == SIZE_MAX || windowSum[best] <= 0)
            break;
        for (size_t k = best; k < best + w; ++k)
            taken[k] = true;
        out.push_back(best);
    }
    return out;
}

} // namespace

std::vector<WorstWindow> findWorstWindows(const Experiment& e, const ExperimentReplay& r,
                                          const ExperimentScore& s, const sim::SimModel& model,
                                          double window_s, int count) {
    std::vector<WorstWindow> out;
    const size_t n = std::min(e.table.rows(), r.t_s.size());
    if (n < 2)
        return out;
    std::string channel;
    const std::vector<double> series = localisableResidual(e, r, s, n, &channel);
    const double dt = (r.t_s[n - 1] - r.t_s[0]) / static_cast<double>(n - 1);
    const size_t w = std::max<size_t>(2, static_cast<size_t>(std::lround(window_s / dt)));
    if (n < w)
        return out;
    double total = 0;
    for (double v : series)
        if (std::isfinite(v))
            total += v;
    if (total <= 0)
        return out;
    std::vector<double> windowSum(n - w + 1, 0.0);
    for (size_t i = 0; i + w <= n; ++i)
        for (size_t k = i; k < i + w; ++k)
            if (std::isfinite(series[k]))
                windowSum[i] += series[k];
    for (size_t best : largestWindows(windowSum, n, w, count)) {
        WorstWindow ww;
        ww.experiment = e.id;
        ww.channel = channel == "scored" && !e.channels.empty() ? joinNames(e.channels) : channel;
        ww.t0_s = r.t_s[best];
        ww.t1_s = r.t_s[best + w - 1];
        ww.meanResidual = windowSum[best] / static_cast<double>(w);
        ww.shareOfExperiment = windowSum[best] / total;
        describeActivity(e, r, model, best, w, ww);
        out.push_back(std::move(ww));
    }
    return out;
}

std::vector<ExperimentScore> scoreModel(const sim::SimModel& model, const Dataset&,
                                        const std::vector<const Experiment*>& experiments,
                                        int threads) {
    std::vector<ExperimentScore> scores(experiments.size());
    replayAll(model, experiments, threads, {}, [&](size_t i, ExperimentReplay&& r) {
        scores[i] = scoreExperiment(*experiments[i], r);
        return true;
    });
    return scores;
}

ComparisonResult compareModel(const sim::SimModel& model, const Dataset& data,
                              const CompareOptions& opt) {
    requireSimulatedSetups(data);
    const auto t0 = std::chrono::steady_clock::now();
    ComparisonResult result;
    std::vector<const Experiment*> list;
    for (const auto& e : data.experiments)
        if (opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), e.id) != opt.only.end())
            list.push_back(&e);
    result.replays.resize(list.size());
    result.experiments.resize(list.size());
    ReplayOptions ro;
    ro.allLegs = opt.allLegs;
    std::atomic<int> done{0};
    std::mutex progressMutex;
    result.cancelled =
        !replayAll(model, list, opt.threads, ro, [&](size_t i, ExperimentReplay&& r) {
            result.replays[i] = std::move(r);
            result.experiments[i] = scoreExperiment(*list[i], result.replays[i]);
            if (!opt.progress)
                return true;
            std::lock_guard<std::mutex> lock(progressMutex); // reports in order of `done`
            Progress p;
            p.stage = "comparing";
            p.done = ++done;
            p.total = static_cast<int64_t>(list.size());
            p.fraction = fractionOf(p.done, p.total);
            return opt.progress(p);
        });
    std::vector<std::pair<double, WorstWindow>> windows;
    for (size_t i = 0; i < list.size(); ++i) {
        const Experiment& e = *list[i];
        const ExperimentScore& s = result.experiments[i];
        if (e.weight > 0)
            result.totalError += s.weighted;
        else
            result.heldOutError += s.error;
        for (const auto& w : result.replays[i].warnings)
            result.warnings.push_back(w);
        if (s.blewUp && !result.replays[i].blewUp)
            result.warnings.push_back(e.id + ": the simulation gave no finite value for a "
                                             "measured sample of a scored channel");
        if (s.skippedSamples > 0)
            result.warnings.push_back(e.id + ": " + std::to_string(s.skippedSamples) +
                                      " samples of the scored channels are not measured (NaN)"
                                      " and were skipped");
        for (auto& w : findWorstWindows(e, result.replays[i], s, model, opt.window_s, 3))
            windows.emplace_back(std::max(e.weight, 1.0) * s.error * w.shareOfExperiment, w);
        for (auto& t : residualTests(e, result.replays[i], opt.maxLag))
            result.residualTests.push_back(std::move(t));
    }
    std::stable_sort(windows.begin(), windows.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (size_t i = 0; i < windows.size() && static_cast<int>(i) < opt.worstWindows; ++i)
        result.worstWindows.push_back(windows[i].second);
    result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

Json comparisonToJson(const ComparisonResult& r) {
    Json experiments = Json::array();
    for (const auto& s : r.experiments) {
        Json rms = Json::object();
        for (const auto& c : s.channels)
            rms[c.channel] = c.rms;
        experiments.push_back({{"id", s.id},
                               {"score", scoreName(s.score)},
                               {"weight", s.weight},
                               {"error", s.error},
                               {"weighted_error", s.weighted},
                               {"rms_distance", s.rmsDistance},
                               {"rms", rms},
                               {"diverged", s.blewUp},
                               {"unmeasured_samples", s.skippedSamples}});
    }
    Json windows = Json::array();
    for (const auto& w : r.worstWindows)
        windows.push_back({{"experiment", w.experiment},
                           {"channel", w.channel},
                           {"t0_s", w.t0_s},
                           {"t1_s", w.t1_s},
                           {"mean_residual", w.meanResidual},
                           {"share_of_experiment", w.shareOfExperiment},
                           {"moving", w.moving},
                           {"reversing", w.reversing},
                           {"loaded", w.loaded},
                           {"saturated", w.saturated},
                           {"feet_in_contact", w.feetInContact},
                           {"activity", w.activity}});
    Json tests = Json::array();
    int adequate = 0;
    for (const auto& t : r.residualTests) {
        adequate += t.adequate();
        tests.push_back(
            {{"experiment", t.experiment},
             {"channel", t.channel},
             {"samples", t.samples},
             {"band", t.band},
             {"autocorrelation_lag1", t.autocorrelation.empty() ? 0.0 : t.autocorrelation[0]},
             {"autocorrelation_outside", t.autocorrelationOutside},
             {"max_lag", t.maxLag},
             {"white", t.white},
             {"max_cross_command", t.maxCrossCommand},
             {"max_cross_command_lag", t.maxCrossCommandLag},
             {"max_cross_velocity", t.maxCrossVelocity},
             {"max_cross_velocity_lag", t.maxCrossVelocityLag},
             {"uncorrelated", t.uncorrelated},
             {"adequate", t.adequate()}});
    }
    return {{"total_error", r.totalError},
            {"heldout_error", r.heldOutError},
            {"experiments", experiments},
            {"worst_windows", windows},
            {"residual_tests",
             {{"adequate", adequate},
              {"tested", static_cast<int>(r.residualTests.size())},
              {"channels", tests}}},
            {"warnings", r.warnings},
            {"wall_s", r.wall_s}};
}

} // namespace gs::ident
