#include "ident/diagnose.h"
#include "common/error.h"
#include "common/parallel.h"
#include "ident/diagnose_fit.h"
#include "ident/objective.h"
#include "sim/parameters.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

namespace gs::ident {

namespace {

using namespace diagnosis;

enum class Visibility { Stand, Floor, Both };

Visibility visibilityOf(const std::string& effect) {
    if (effect == "soft_floor" || effect == "foot_friction" || effect == "payload")
        return Visibility::Floor;
    if (effect == "weak_servo" || effect == "joint_friction")
        return Visibility::Both;
    return Visibility::Stand;
}

/// An effect on what is measured only, not on the motion: it is seen on its own joint's angle
/// channel alone, which the scored channels (feet, end positions) never include, so it is fitted
/// and judged on every channel, without refitting the servo it does not touch.
bool measurementOnly(const std::string& effect) {
    return effect == "sensor_offset";
}

ExperimentList select(const ExperimentList& list,
                      const std::function<bool(const Experiment&)>& keep) {
    ExperimentList out;
    for (const Experiment* e : list)
        if (keep(*e))
            out.push_back(e);
    return out;
}

std::vector<std::string> ids(const ExperimentList& list) {
    std::vector<std::string> out;
    for (const Experiment* e : list)
        out.push_back(e->id);
    return out;
}

/// The leg a stand experiment scores (its foot channels), -1 if none.
int legOf(const Experiment& e) {
    for (const auto& ch : e.channels)
        if (ch.rfind("foot", 0) == 0)
            return legOfChannel(ch);
    return -1;
}

double sumSquares(const std::vector<double>& r) {
    double s = 0;
    for (double v : r)
        s += v * v;
    return s;
}

/// A joint the model loads beyond this torque would be at the limit of a weak servo (the
/// candidate's range starts here).
constexpr double kLoadedTorque_nm = 0.2;

/// The joint a per-joint effect most plausibly sits on, from the base model's residuals: for
/// a sensor offset the largest mean residual of a measured angle; for a weak servo the largest
/// residual while the model loads that joint beyond kLoadedTorque_nm (a joint the floor slip or
/// the trunk misfit moves wrongly, unloaded, is no weak-servo suspect).
int pickJoint(const std::string& effect, const ComparisonResult& base, const Dataset& data) {
    const bool weakServo = effect == "weak_servo";
    std::array<double, robot::kJoints> score{};
    for (size_t i = 0; i < base.experiments.size(); ++i) {
        const Experiment& e = data.experiments[i];
        if (weakServo && e.setup != Setup::Floor)
            continue;
        const ReplayContext& context = base.replays[i].context;
        for (int j = 0; j < robot::kJoints; ++j) {
            const auto res = residualSeries(e, base.replays[i], angleColumnName(j));
            double sum = 0, sq = 0;
            int n = 0;
            for (size_t k = 0; k < res.size(); ++k) {
                if (!std::isfinite(res[k]))
                    continue;
                ++n;
                sum += res[k];
                const bool loaded = k < context.torque_nm.size() &&
                                    std::abs(context.torque_nm[k][j]) >= kLoadedTorque_nm;
                if (!weakServo || loaded)
                    sq += res[k] * res[k];
            }
            if (n == 0)
                continue;
            score[j] += weakServo ? std::sqrt(sq / n) : std::abs(sum / n);
        }
    }
    return static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
}

std::string percent(double share) {
    std::ostringstream s;
    s << static_cast<int>(std::lround(100 * share)) << " %";
    return s.str();
}

std::string describeFit(const CandidateResult& c) {
    std::ostringstream s;
    s.precision(3);
    const sim::EffectInfo* info = sim::findEffect(c.effect);
    bool first = true;
    for (const auto& p : info->parameters) {
        auto it = c.values.find(p);
        if (it == c.values.end())
            continue;
        s << (first ? "" : ", ") << p.substr(p.find('.') + 1) << " = " << it->second << " "
          << sim::parameterInfo(p).unit;
        first = false;
    }
    if (!c.joint.empty())
        s << " on " << c.joint;
    return s.str();
}

// The experiment lists of a data set the diagnosis works with.
struct Lists {
    ExperimentList fit, held, stand, floor, foldA, foldB;
};

Lists listsOf(const Dataset& data) {
    Lists l;
    l.fit = fitExperiments(data);
    l.held = heldOutExperiments(data);
    l.stand = select(l.fit, [](const Experiment& e) { return e.setup == Setup::Stand; });
    l.floor = select(l.fit, [](const Experiment& e) { return e.setup == Setup::Floor; });
    l.foldA = select(l.stand, [](const Experiment& e) {
        int leg = legOf(e);
        return leg >= 0 && leg < 3;
    });
    l.foldB = select(l.stand, [](const Experiment& e) { return legOf(e) >= 3; });
    return l;
}

// cross-validation of a servo fit between the two sides' stand experiments
double crossValidate(const sim::SimModel& m, const std::vector<std::string>& names,
                     const Dataset& data, const Lists& l, int threads, int refineIterations) {
    if (l.foldA.empty() || l.foldB.empty())
        return 0.0;
    const Fit a = fitParameters(m, data, names, l.foldA, threads, refineIterations, {});
    const Fit b = fitParameters(m, data, names, l.foldB, threads, refineIterations, {});
    return sumError(a.model, data, l.foldB, threads, true) +
           sumError(b.model, data, l.foldA, threads, true);
}

/// Sum over `list` of one channel's mean square residual.
double channelError(const sim::SimModel& m, const Dataset& data, const ExperimentList& list,
                    int threads, const std::string& channel) {
    double sum = 0;
    for (const ExperimentScore& sc : scoreModel(m, data, list, threads))
        for (const ChannelError& c : sc.channels)
            if (c.channel == channel)
                sum += c.rms * c.rms;
    return sum;
}

/// A candidate must remove at least this share of the error on its fit experiments.
constexpr double kMinFitGain = 0.1;

const ExperimentList& listFor(const Lists& l, Visibility v) {
    return v == Visibility::Stand ? l.stand : v == Visibility::Floor ? l.floor : l.fit;
}

/// Floor fits cost the most: they start first so that the workers finish together.
int costRank(const std::string& effect) {
    switch (visibilityOf(effect)) {
    case Visibility::Both:
        return 0;
    case Visibility::Floor:
        return 1;
    case Visibility::Stand:
        break;
    }
    return 2;
}

/// "the measured angle of leg4_coxa reads 4.9 deg off the model's ..." for a sensor offset:
/// the mean residual of that joint's angle in each experiment that measures it.
std::string offsetEvidence(const std::string& joint, const ComparisonResult& base,
                           const Dataset& data) {
    const auto index = sim::parseJointName(joint);
    if (!index)
        return {};
    const std::string column = angleColumnName(*index);
    double lo = 1e9, hi = -1e9;
    int experiments = 0;
    for (size_t i = 0; i < base.replays.size() && i < data.experiments.size(); ++i) {
        double sum = 0;
        int n = 0;
        for (double v : residualSeries(data.experiments[i], base.replays[i], column))
            if (std::isfinite(v)) {
                sum += v;
                ++n;
            }
        if (n == 0)
            continue;
        lo = std::min(lo, sum / n);
        hi = std::max(hi, sum / n);
        ++experiments;
    }
    if (experiments == 0)
        return {};
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "the measured angle of " << joint << " (" << column
      << ") reads off the model's by a mean of " << lo << " to " << hi << " deg in each of the "
      << experiments << " experiments that measure it, at rest as in motion; ";
    return s.str();
}

std::string verdictExplanation(const DiagnoseResult& out, const ComparisonResult& baseCompare,
                               const Dataset& data) {
    std::ostringstream ex;
    ex.precision(3);
    if (out.verdict == "none") {
        ex << "No candidate effect improves the held-out error significantly";
        if (!out.ranking.empty())
            ex << " (best: " << out.ranking[0].effect << ", score " << out.ranking[0].score << ")";
        int adequate = 0;
        for (const auto& t : baseCompare.residualTests)
            adequate += t.adequate();
        ex << "; " << adequate << " of " << baseCompare.residualTests.size()
           << " residual channels pass the whiteness and cross-correlation tests.";
        return ex.str();
    }
    const CandidateResult& best = out.ranking[0];
    int reversing = 0, saturated = 0;
    for (const auto& w : out.evidence) {
        reversing += !w.reversing.empty();
        saturated += !w.saturated.empty();
    }
    const double shareHeld =
        best.heldoutBefore > 0 ? 1 - best.heldoutAfter / best.heldoutBefore : 0;
    const double shareFit = best.errorBefore > 0 ? 1 - best.errorAfter / best.errorBefore : 0;
    const std::string offset =
        measurementOnly(best.effect) ? offsetEvidence(best.joint, baseCompare, data) : "";
    if (!offset.empty())
        ex << offset;
    else if (best.effect == "backlash" && reversing > 0)
        ex << reversing << " of the " << out.evidence.size()
           << " worst windows fall where a joint reverses its velocity; ";
    else if (saturated > 0 && (best.effect == "weak_servo" || best.effect == "joint_friction"))
        ex << saturated << " of the worst windows have a joint at its torque limit; ";
    else if (!out.evidence.empty())
        ex << "the error concentrates in " << out.evidence[0].activity << "; ";
    ex << sim::findEffect(best.effect)->meaning << " (" << describeFit(best) << ") removes "
       << percent(shareFit) << " of the fit error and " << percent(shareHeld)
       << " of the held-out error";
    if (!best.note.empty())
        ex << "; " << best.note;
    ex << ".";
    return ex.str();
}

} // namespace

CandidateResult fitCandidate(const CandidateTask& task, const Dataset& data, int threads) {
    const auto started = std::chrono::steady_clock::now();
    const Lists lists = listsOf(data);
    const std::string& effect = task.effect;
    const sim::EffectInfo* info = sim::findEffect(effect);
    if (!info)
        throwInputError("", "candidates", "unknown effect", effect);
    CandidateResult r;
    r.effect = effect;
    auto finish = [&]() -> CandidateResult& {
        r.wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return r;
    };
    sim::SimModel start = task.base;
    sim::setEffectEnabled(start, effect, true);
    for (const auto& p : info->parameters)
        sim::setParameter(start, p, sim::parameterInfo(p).defaultValue);
    if (effect == "weak_servo" || effect == "sensor_offset") {
        (effect == "weak_servo" ? start.effects.weakServo.joint
                                : start.effects.sensorOffset.joint) = task.joint;
        r.joint = sim::jointName(task.joint);
    }
    const Visibility vis = visibilityOf(effect);
    const ExperimentList& on = listFor(lists, vis);
    if (on.empty()) {
        r.note = "no experiment in this data set can see it";
        return finish();
    }
    r.fitExperiments = ids(on);
    std::vector<std::string> names = info->parameters;
    if (vis == Visibility::Stand && !measurementOnly(effect))
        names.insert(names.end(), task.servo.begin(), task.servo.end());
    // floor experiments cost ~10x the stand ones: fewer refinement steps there
    const int iterations =
        vis == Visibility::Stand ? task.refineIterations : std::min(task.refineIterations, 3);
    const Measure measure{task.measure, task.noise};
    r.measure = task.measure;
    const Grid grid = gridFor(effect, measure.kind);
    // Fitted together with the trunk mass: the base's has absorbed the payload, or stands in
    // for the slip of the feet (a heavier trunk is slower too).
    if ((effect == "payload" || effect == "foot_friction") &&
        measure.kind == ErrorMeasure::AllChannels)
        names.push_back("trunk_mass");
    const Fit fitted = fitParameters(start, data, names, on, threads, iterations, grid, measure);
    r.model = fitted.model;
    r.parameters = names;
    for (const auto& p : names)
        r.values[p] = sim::getParameter(r.model, p);
    double baseError = task.baseErrorOn;
    std::vector<double> baseResiduals = task.baseResidualsOn;
    if (baseResiduals.empty()) {
        const auto base = objectiveFor(task.base, data, {}, on, threads, measure);
        baseError = base->error({});
        baseResiduals = base->residuals({});
    }
    r.errorBefore = baseError;
    r.errorAfter = fitted.error;
    r.heldoutBefore = task.baseHeldout;
    const double rFit = r.errorBefore > 0 ? 1.0 - r.errorAfter / r.errorBefore : 0.0;
    if (rFit < kMinFitGain) {
        // It cannot be significant: spare the held-out replays and the cross-validation.
        r.heldoutAfter = r.heldoutBefore;
        r.score = rFit;
        r.note = "cuts the fit error by " + percent(rFit) + " only: not tried on held-out data";
        return finish();
    }
    if (!measurementOnly(effect))
        r.heldoutAfter = heldoutError(r.model, data, lists.held, threads, measure);
    // BIC on the least-squares residuals of the fit experiments
    const std::vector<double>& r1 = fitted.residuals;
    const double n = static_cast<double>(baseResiduals.size());
    const double k = static_cast<double>(info->parameters.size());
    r.deltaBic =
        n * std::log(std::max(sumSquares(r1), 1e-30) / std::max(sumSquares(baseResiduals), 1e-30)) +
        k * std::log(n);
    // held-out improvement: verification gaits, and the stand cross-validation
    const double rHeld = r.heldoutBefore > 0 ? 1.0 - r.heldoutAfter / r.heldoutBefore : 0.0;
    double rCv = 0;
    // A leg-wise cross-validation cannot test a one-joint effect (the other side's fold never
    // sees that joint); the verification gaits, which measure every joint, do.
    // Its held-out error is that of its own channel: an offset fitted on the stand must
    // predict the offset of the same sensor in gaits on the floor, whatever else the model
    // still gets wrong there.
    if (measurementOnly(effect)) {
        if (!lists.held.empty()) {
            const std::string column = angleColumnName(task.joint);
            r.heldoutBefore = channelError(task.base, data, lists.held, threads, column);
            r.heldoutAfter = channelError(r.model, data, lists.held, threads, column);
            std::ostringstream s;
            s.precision(3);
            s << "held-out: " << column << " on the verification gaits, mean square "
              << r.heldoutBefore << " -> " << r.heldoutAfter << " deg^2";
            r.note = s.str();
        }
        r.score = r.heldoutBefore > 0 ? 1.0 - r.heldoutAfter / r.heldoutBefore : rFit;
        r.significant = r.score >= 0.2 && rFit >= kMinFitGain && r.deltaBic < -10;
        return finish();
    }
    if (vis == Visibility::Stand && task.baseCv > 0) {
        const double cv = crossValidate(start, names, data, lists, threads, task.refineIterations);
        rCv = 1.0 - cv / task.baseCv;
        std::ostringstream s;
        s.precision(3);
        s << "stand cross-validation error " << task.baseCv << " -> " << cv;
        r.note = s.str();
    }
    r.score = vis == Visibility::Stand && !lists.held.empty() ? 0.5 * (rHeld + rCv)
              : vis == Visibility::Stand                      ? rCv
              : lists.held.empty()                            ? rFit
                                                              : rHeld;
    r.significant = r.score >= 0.2 && rFit >= kMinFitGain && r.deltaBic < -10;
    return finish();
}

DiagnoseResult diagnose(const sim::SimModel& current, const Dataset& data,
                        const DiagnoseOptions& opt) {
    requireSimulatedSetups(data);
    const auto t0 = std::chrono::steady_clock::now();
    const int threads = opt.threads > 0 ? opt.threads : defaultThreadCount();
    DiagnoseResult out;
    std::mutex reportMutex;
    std::atomic<bool> cancelled{false};
    auto report = [&](const std::string& stage, double fraction) {
        std::lock_guard<std::mutex> lock(reportMutex);
        if (opt.progress && !cancelled && !opt.progress(stage, fraction))
            cancelled = true;
        return !cancelled.load();
    };
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };

    const Lists lists = listsOf(data);
    if (lists.fit.empty())
        throwInputError(data.folder, "experiments", "no experiment with weight > 0 to fit");
    std::vector<std::string> candidates = opt.candidates;
    if (candidates.empty())
        for (const auto& e : sim::allEffects())
            if (!sim::effectEnabled(current, e.name))
                candidates.push_back(e.name);
    for (const std::string& effect : candidates)
        if (!sim::findEffect(effect))
            throwInputError("", "candidates", "unknown effect", effect);

    // 1. Re-identify the current model: servo (and enabled effects) on the stand, trunk mass
    //    on the floor.
    report("re-identifying the base model", 0.02);
    std::vector<std::string> servo = {"k", "omega_max"};
    for (const auto& e : sim::enabledEffects(current))
        for (const auto& p : sim::findEffect(e)->parameters)
            servo.push_back(p);
    sim::SimModel base = current;
    if (!lists.stand.empty())
        base =
            fitParameters(base, data, servo, lists.stand, threads, opt.refineIterations, {}).model;
    // The measure of the candidates that act on the floor (and of the base's trunk mass fit,
    // so that the base has absorbed what it can in the same measure).
    const Measure floorMeasure{opt.allChannels ? ErrorMeasure::AllChannels : ErrorMeasure::Scored,
                               opt.sensorNoise};
    const Measure everyChannel{ErrorMeasure::AllChannels, opt.sensorNoise};
    auto measureOf = [&](const std::string& effect) {
        if (measurementOnly(effect))
            return everyChannel;
        return visibilityOf(effect) == Visibility::Stand ? Measure{} : floorMeasure;
    };
    if (!lists.floor.empty() && !cancelled)
        base = fitParameters(base, data, {"trunk_mass"}, lists.floor, threads, 2,
                             trunkMassGrid(floorMeasure.kind), floorMeasure)
                   .model;
    out.baseModel = base;
    // The base model's error and residuals on each candidate's fit experiments (stand, floor,
    // both) in its measure, computed once per list and measure rather than once per candidate.
    using ListAndMeasure = std::pair<Visibility, ErrorMeasure>;
    std::map<ListAndMeasure, std::pair<double, std::vector<double>>> baseOn;
    bool haveBaseError = false;
    for (const std::string& effect : candidates) {
        const ListAndMeasure key{visibilityOf(effect), measureOf(effect).kind};
        if (baseOn.count(key) || listFor(lists, key.first).empty())
            continue;
        const auto f =
            objectiveFor(base, data, {}, listFor(lists, key.first), threads, measureOf(effect));
        baseOn[key] = {f->error({}), f->residuals({})};
        if (key.first == Visibility::Both && !haveBaseError) { // eq. 8 from the same replays
            for (const ExperimentScore& sc : f->scores({}))
                out.baseError += sc.weighted;
            haveBaseError = true;
        }
    }
    if (!haveBaseError)
        out.baseError = sumError(base, data, lists.fit, threads, true);
    out.baseHeldout = sumError(base, data, lists.held, threads, false);
    std::map<ErrorMeasure, double> baseHeldoutIn{{ErrorMeasure::Scored, out.baseHeldout}};
    for (const std::string& effect : candidates)
        if (!baseHeldoutIn.count(measureOf(effect).kind))
            baseHeldoutIn[measureOf(effect).kind] =
                heldoutError(base, data, lists.held, threads, measureOf(effect));
    const double baseCv = crossValidate(base, servo, data, lists, threads, opt.refineIterations);

    report("comparing the base model with the data", 0.1);
    CompareOptions co;
    co.threads = threads;
    const ComparisonResult baseCompare = compareModel(base, data, co);
    out.evidence = baseCompare.worstWindows;

    // 2. Each candidate: add it, fit it on the experiments that can see it.
    std::vector<CandidateTask> tasks;
    for (const std::string& effect : candidates) {
        CandidateTask t;
        t.effect = effect;
        t.base = base;
        if (effect == "weak_servo" || effect == "sensor_offset")
            t.joint = pickJoint(effect, baseCompare, data);
        t.servo = servo;
        const Measure m = measureOf(effect);
        t.measure = m.kind;
        t.noise = m.noise;
        t.baseHeldout = baseHeldoutIn.at(m.kind);
        t.baseCv = baseCv;
        t.refineIterations = opt.refineIterations;
        const auto& [error, residuals] = baseOn[{visibilityOf(effect), m.kind}];
        t.baseErrorOn = error;
        t.baseResidualsOn = residuals;
        tasks.push_back(std::move(t));
    }
    if (opt.candidateBackend && !cancelled) {
        if (report("fitting " + std::to_string(tasks.size()) + " candidates", 0.15))
            out.ranking = opt.candidateBackend(tasks);
    } else if (!cancelled) {
        // In parallel, each fit on one thread when there are enough of them; results by index,
        // so the outcome does not depend on the number of threads.
        std::vector<size_t> order(tasks.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
            return costRank(tasks[a].effect) < costRank(tasks[b].effect);
        });
        const int outer = std::max(1, std::min<int>(threads, static_cast<int>(tasks.size())));
        const int inner = std::max(1, threads / outer);
        std::vector<CandidateResult> results(tasks.size());
        std::atomic<int> done{0};
        parallelFor(order.size(), outer, [&](size_t k, int) {
            if (cancelled)
                return;
            results[order[k]] = fitCandidate(tasks[order[k]], data, inner);
            report("fitted candidate " + tasks[order[k]].effect + " (" +
                       std::to_string(static_cast<int>(elapsed())) + " s)",
                   0.15 + 0.8 * (++done) / static_cast<double>(tasks.size()));
        });
        out.ranking = std::move(results);
    }
    if (cancelled) {
        out.cancelled = true;
        out.verdict = "none";
        out.explanation = "cancelled before every candidate was fitted";
        out.ranking.clear();
        out.wall_s = elapsed();
        return out;
    }
    std::stable_sort(out.ranking.begin(), out.ranking.end(),
                     [](const CandidateResult& a, const CandidateResult& b) {
                         if (a.significant != b.significant)
                             return a.significant;
                         return a.score > b.score;
                     });

    // The winner of a stand fit is re-identified once more on the floor (trunk mass), as the
    // base model was, before its held-out error is taken. The base's trunk mass may have
    // absorbed part of the missing effect, so the search starts afresh over a grid.
    if (!out.ranking.empty() && out.ranking[0].significant && !lists.floor.empty() &&
        visibilityOf(out.ranking[0].effect) == Visibility::Stand &&
        !measurementOnly(out.ranking[0].effect)) {
        report("re-identifying " + out.ranking[0].effect + " on the floor", 0.95);
        CandidateResult& best = out.ranking[0];
        best.model = fitParameters(best.model, data, {"trunk_mass"}, lists.floor, threads, 2,
                                   grid1({0.8, 1.0, 1.2, 1.4}))
                         .model;
        best.values["trunk_mass"] = sim::getParameter(best.model, "trunk_mass");
        best.heldoutAfter = sumError(best.model, data, lists.held, threads, false);
    }

    // 3. Verdict and explanation.
    out.verdict =
        !out.ranking.empty() && out.ranking[0].significant ? out.ranking[0].effect : "none";
    out.explanation = verdictExplanation(out, baseCompare, data);
    report("done", 1.0);
    out.wall_s = elapsed();
    return out;
}

Json diagnoseToJson(const DiagnoseResult& r) {
    Json ranking = Json::array();
    for (const auto& c : r.ranking) {
        Json values = Json::object();
        for (const auto& [k, v] : c.values)
            values[k] = v;
        ranking.push_back({{"effect", c.effect},
                           {"parameters", values},
                           {"joint", c.joint},
                           {"fit_experiments", c.fitExperiments},
                           {"error_before", c.errorBefore},
                           {"error_after", c.errorAfter},
                           {"heldout_before", c.heldoutBefore},
                           {"heldout_after", c.heldoutAfter},
                           {"measure", errorMeasureName(c.measure)},
                           {"delta_bic", c.deltaBic},
                           {"score", c.score},
                           {"significant", c.significant},
                           {"note", c.note},
                           {"wall_s", c.wall_s}});
    }
    Json evidence = Json::array();
    for (const auto& w : r.evidence)
        evidence.push_back(w.activity);
    Json base = Json::object();
    for (const auto& name : sim::freeParameterNames(r.baseModel))
        base[name] = sim::getParameter(r.baseModel, name);
    return {{"verdict", r.verdict},    {"base_error", r.baseError}, {"base_heldout", r.baseHeldout},
            {"base_parameters", base}, {"ranking", ranking},        {"explanation", r.explanation},
            {"evidence", evidence},    {"wall_s", r.wall_s},        {"cancelled", r.cancelled}};
}

} // namespace gs::ident
