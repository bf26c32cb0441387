#include "ident/diagnose.h"
#include "common/error.h"
#include "common/parallel.h"
#include "ident/diagnose_explain.h"
#include "ident/diagnose_fit.h"
#include "ident/objective.h"
#include "sim/engine.h"
#include "sim/parameters.h"
#include "sim/simulator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

namespace gs::ident {

namespace {

using namespace diagnosis;

/// A joint the model loads beyond this torque would be at the limit of a weak servo (the
/// candidate's range starts here).
constexpr double kLoadedTorque_nm = 0.2;

/// How plausibly a per-joint effect sits on each joint, from the base model's residuals: for
/// a sensor offset a measured angle's mean residual; for a weak servo its residual while the
/// model loads that joint beyond kLoadedTorque_nm (a joint the floor slip or the trunk misfit
/// moves wrongly, unloaded, is no weak-servo suspect; a joint never so loaded scores 0).
std::array<double, robot::kJoints> jointScores(sim::JointPick pick, const ComparisonResult& base,
                                               const Dataset& data) {
    const bool weakServo = pick == sim::JointPick::LargestLoadedResidual;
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
    return score;
}

/// A weak servo's joint: the residual scores name the suspects (every joint the model loads
/// beyond the candidate's range), and the data choose among them: the suspect where the effect,
/// at its start values (one error each), fits the candidate's experiments best. The
/// largest loaded residual alone was the wrong joint whenever another missing effect moved a
/// loaded femur more than the weak tibia did (the pairs table's two weak-tibia misses: a
/// latency or a backlash, and the weak servo tried on a femur).
int screenWeakServo(const std::string& effect, const std::array<double, robot::kJoints>& score,
                    const sim::SimModel& base, const Dataset& data, const ExperimentList& on,
                    int threads, const Measure& measure,
                    const std::function<bool(size_t, size_t)>& screened) {
    std::vector<int> suspects;
    for (int j = 0; j < robot::kJoints; ++j)
        if (score[j] > 0)
            suspects.push_back(j);
    std::stable_sort(suspects.begin(), suspects.end(),
                     [&](int a, int b) { return score[a] > score[b]; });
    if (suspects.empty())
        return 0; // no joint is loaded: nothing to tell them apart
    if (suspects.size() == 1 || on.empty())
        return suspects.front();

    const std::vector<std::string>& names = sim::findEffect(effect)->parameters;
    std::vector<double> defaults;
    for (const std::string& p : names)
        defaults.push_back(sim::parameterInfo(p).defaultValue);
    Grid values = gridFor(effect, measure.kind);
    if (values.empty())
        values.push_back(defaults);
    int best = suspects.front();
    double bestError = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < suspects.size(); ++i) {
        if (!screened(i, suspects.size()))
            break;
        const int joint = suspects[i];
        sim::SimModel m = base;
        sim::setEffectEnabled(m, effect, true);
        sim::setEffectJoint(m, effect, joint);
        for (const std::vector<double>& point : values) {
            for (size_t k = 0; k < names.size(); ++k)
                sim::setParameter(m, names[k], k < point.size() ? point[k] : defaults[k]);
            const double error = objectiveFor(m, data, {}, on, threads, measure)->error({});
            if (error < bestError) {
                bestError = error;
                best = joint;
            }
        }
    }
    return best;
}

/// Floor fits cost the most: they start first so that the workers finish together.
int costRank(const std::string& effect) {
    switch (effectOf(effect).description().diagnosis.setups) {
    case sim::Setups::Both:
        return 0;
    case sim::Setups::Floor:
        return 1;
    case sim::Setups::Stand:
    case sim::Setups::Bench:
        break;
    }
    return 2;
}

const sim::DiagnosisHints& hintsOf(const std::string& effect) {
    return effectOf(effect).description().diagnosis;
}

std::vector<std::string> candidatesOf(const sim::SimModel& current, const DiagnoseOptions& opt,
                                      std::vector<std::string>& warnings) {
    std::vector<std::string> candidates = opt.candidates;
    if (candidates.empty())
        for (const auto& e : sim::allEffects()) {
            if (hintsOf(e.name).setups == sim::Setups::Bench || sim::effectEnabled(current, e.name))
                continue;
            if (const std::string why = sim::engineCannotExpress(current, e.name); !why.empty())
                warnings.push_back(e.name + ": not a candidate on the " +
                                   sim::engineName(current.engine) + " engine (" + why + ")");
            else if (sim::canActTogether(current, e.name))
                candidates.push_back(e.name);
            else
                warnings.push_back(e.name + ": not a candidate, it would drive a joint that an "
                                            "effect of the model drives already");
        }
    for (const std::string& effect : candidates) {
        effectOf(effect); // names an unknown one
        if (const std::string why = sim::engineCannotExpress(current, effect); !why.empty())
            throwInputError(current.sourceFile, "candidates",
                            "the " + sim::engineName(current.engine) +
                                " engine cannot express this effect (" + why + ")",
                            effect);
    }
    return candidates;
}

Progress stageAt(std::string stage, double fraction, int64_t done = 0, int64_t total = 0) {
    Progress p;
    p.stage = std::move(stage);
    p.fraction = fraction;
    p.done = done;
    p.total = total;
    return p;
}

/// What the stages of a diagnosis share.
struct Run {
    const Dataset& data;
    const DiagnoseOptions& opt;
    int threads;
    Lists lists;
    ProgressCallback report;
    const std::atomic<bool>& cancelled;

    /// The measure of the candidates that act on the floor (and of the base's trunk mass
    /// fit, so that the base has absorbed what it can in the same measure).
    Measure floorMeasure() const {
        return {opt.allChannels ? ErrorMeasure::AllChannels : ErrorMeasure::Scored,
                opt.sensorNoise};
    }
    Measure measureOf(const std::string& effect) const {
        switch (hintsOf(effect).channels) {
        case sim::Channels::All:
            return {ErrorMeasure::AllChannels, opt.sensorNoise};
        case sim::Channels::AllByDefault:
            return floorMeasure();
        case sim::Channels::Scored:
            break;
        }
        return Measure{};
    }
};

/// The compass search's budget per floor parameter when the model carries floor effects.
constexpr int kFloorSearchEvaluations = 12;

/// The parameters re-identified with the base model: on the stand the servo's and those of the
/// enabled effects the stand sees; on the floor the trunk mass and those of the enabled effects
/// only the floor sees (a payload or soft floor added by an earlier step of the loop, fitted
/// then with a few floor iterations only, is refined here).
struct BaseParameters {
    std::vector<std::string> stand = {"k", "omega_max"};
    std::vector<std::string> floor = {"trunk_mass"};
};

BaseParameters baseParametersOf(const sim::SimModel& current) {
    BaseParameters out;
    for (const auto& e : sim::enabledEffects(current)) {
        auto& to = hintsOf(e).setups == sim::Setups::Floor ? out.floor : out.stand;
        for (const auto& p : sim::findEffect(e)->parameters)
            to.push_back(p);
    }
    return out;
}

/// 1. Re-identifies the current model: servo and stand-seen effects on the stand, trunk mass
///    and floor effects on the floor (with the profiles of the compass-searched ones).
Fit reidentify(const Run& run, const sim::SimModel& current, const BaseParameters& params) {
    Fit base{current, 0, {}, {}};
    if (!run.lists.stand.empty())
        base.model = fitParameters(base.model, run.data, params.stand, run.lists.stand, run.threads,
                                   run.opt.refineIterations, {})
                         .model;
    if (run.lists.floor.empty() || run.cancelled)
        return base;
    const Grid trunk = trunkMassGrid(run.floorMeasure().kind);
    if (params.floor.size() == 1)
        return fitParameters(base.model, run.data, params.floor, run.lists.floor, run.threads, 2,
                             trunk, run.floorMeasure());
    return searchParameters(base.model, run.data, params.floor, run.lists.floor, run.threads,
                            kFloorSearchEvaluations * static_cast<int>(params.floor.size()), trunk,
                            run.floorMeasure());
}

/// The base model's figures the candidates are compared with.
struct BaseFigures {
    using ListAndMeasure = std::pair<sim::Setups, ErrorMeasure>;
    std::map<ListAndMeasure, std::pair<double, std::vector<double>>> on; // error, residuals
    std::map<ErrorMeasure, double> heldout;
    double cv = 0;
};

/// The base model's error and residuals on each candidate's fit experiments (stand, floor,
/// both) in its measure, computed once per list and measure rather than once per candidate;
/// its held-out error in each measure; eq. 8 on the fit experiments into `out`.
BaseFigures baseFigures(const Run& run, const std::vector<std::string>& candidates,
                        const std::vector<std::string>& servo, DiagnoseResult& out) {
    BaseFigures f;
    const sim::SimModel& base = out.baseModel;
    bool haveBaseError = false;
    for (const std::string& effect : candidates) {
        const BaseFigures::ListAndMeasure key{hintsOf(effect).setups, run.measureOf(effect).kind};
        if (f.on.count(key) || listFor(run.lists, key.first).empty())
            continue;
        const auto o = objectiveFor(base, run.data, {}, listFor(run.lists, key.first), run.threads,
                                    run.measureOf(effect));
        f.on[key] = {o->error({}), o->residuals({})};
        if (key.first == sim::Setups::Both && !haveBaseError) { // eq. 8 from the same replays
            for (const ExperimentScore& sc : o->scores({}))
                out.baseError += sc.weighted;
            haveBaseError = true;
        }
    }
    if (!haveBaseError)
        out.baseError = sumError(base, run.data, run.lists.fit, run.threads, true);
    out.baseHeldout = sumError(base, run.data, run.lists.held, run.threads, false);
    f.heldout[ErrorMeasure::Scored] = out.baseHeldout;
    for (const std::string& effect : candidates)
        if (!f.heldout.count(run.measureOf(effect).kind))
            f.heldout[run.measureOf(effect).kind] =
                heldoutError(base, run.data, run.lists.held, run.threads, run.measureOf(effect));
    f.cv = crossValidate(base, servo, run.data, run.lists, run.threads, run.opt.refineIterations);
    return f;
}

/// The joint a one-joint candidate is fitted on.
int jointFor(const Run& run, const std::string& effect, const sim::SimModel& base,
             const ComparisonResult& compare, const Measure& measure) {
    const sim::JointPick pick = hintsOf(effect).jointPick;
    const auto score = jointScores(pick, compare, run.data);
    if (pick != sim::JointPick::LargestLoadedResidual)
        return static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
    auto screened = [&](size_t done, size_t total) {
        const std::string stage = "screening the joints of " + effect + " (" +
                                  std::to_string(done) + " of " + std::to_string(total) + ")";
        return run.report(
            stageAt(stage, 0.1 + 0.05 * static_cast<double>(done) / static_cast<double>(total)));
    };
    return screenWeakServo(effect, score, base, run.data,
                           listFor(run.lists, hintsOf(effect).setups), run.threads, measure,
                           screened);
}

std::vector<CandidateTask> makeTasks(const Run& run, const std::vector<std::string>& candidates,
                                     const std::vector<std::string>& servo, const BaseFigures& f,
                                     const sim::SimModel& base, const ComparisonResult& compare) {
    std::vector<CandidateTask> tasks;
    for (const std::string& effect : candidates) {
        CandidateTask t;
        t.effect = effect;
        t.base = base;
        const Measure m = run.measureOf(effect);
        if (hintsOf(effect).jointPick != sim::JointPick::None)
            t.joint = jointFor(run, effect, base, compare, m);
        t.servo = servo;
        t.measure = m.kind;
        t.noise = m.noise;
        t.baseHeldout = f.heldout.at(m.kind);
        t.baseCv = f.cv;
        t.refineIterations = run.opt.refineIterations;
        const auto it = f.on.find({hintsOf(effect).setups, m.kind});
        if (it != f.on.end()) {
            t.baseErrorOn = it->second.first;
            t.baseResidualsOn = it->second.second;
        }
        tasks.push_back(std::move(t));
    }
    return tasks;
}

/// 2. Each candidate fitted here, in parallel, each fit on one thread when there are enough
///    of them; results by index, so the outcome does not depend on the number of threads.
std::vector<CandidateResult> fitHere(const Run& run, const std::vector<CandidateTask>& tasks,
                                     const std::function<double()>& elapsed) {
    std::vector<size_t> order(tasks.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return costRank(tasks[a].effect) < costRank(tasks[b].effect);
    });
    const int outer = std::max(1, std::min<int>(run.threads, static_cast<int>(tasks.size())));
    const int inner = std::max(1, run.threads / outer);
    std::vector<CandidateResult> results(tasks.size());
    std::atomic<int> done{0};
    parallelFor(order.size(), outer, [&](size_t k, int) {
        if (run.cancelled)
            return;
        results[order[k]] = fitCandidate(tasks[order[k]], run.data, inner);
        const int n = ++done;
        run.report(stageAt("fitted candidate " + tasks[order[k]].effect + " (" +
                               std::to_string(static_cast<int>(elapsed())) + " s)",
                           0.15 + 0.8 * n / static_cast<double>(tasks.size()), n,
                           static_cast<int64_t>(tasks.size())));
    });
    return results;
}

/// The winner of a stand fit is re-identified once more on the floor (trunk mass), as the
/// base model was, before its held-out error is taken. The base's trunk mass may have
/// absorbed part of the missing effect, so the search starts afresh over a grid.
void refitWinnerOnFloor(const Run& run, DiagnoseResult& out) {
    if (out.ranking.empty() || !out.ranking[0].significant || run.lists.floor.empty())
        return;
    const sim::DiagnosisHints& hints = hintsOf(out.ranking[0].effect);
    if (hints.setups != sim::Setups::Stand || hints.measurementOnly)
        return;
    run.report(stageAt("re-identifying " + out.ranking[0].effect + " on the floor", 0.95));
    CandidateResult& best = out.ranking[0];
    best.model = fitParameters(best.model, run.data, {"trunk_mass"}, run.lists.floor, run.threads,
                               2, grid1({0.8, 1.0, 1.2, 1.4}))
                     .model;
    best.values["trunk_mass"] = sim::getParameter(best.model, "trunk_mass");
    best.heldoutAfter = sumError(best.model, run.data, run.lists.held, run.threads, false);
}

} // namespace

DiagnoseResult diagnose(const sim::SimModel& current, const Dataset& data,
                        const DiagnoseOptions& opt) {
    requireSimulatedSetups(data);
    const auto t0 = std::chrono::steady_clock::now();
    DiagnoseResult out;
    std::mutex reportMutex;
    std::atomic<bool> cancelled{false};
    auto report = [&](const Progress& p) {
        std::lock_guard<std::mutex> lock(reportMutex);
        if (!cancelled && !reportProgress(opt.progress, p))
            cancelled = true;
        return !cancelled.load();
    };
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    const Run run{data,          opt,    opt.threads > 0 ? opt.threads : defaultThreadCount(),
                  listsOf(data), report, cancelled};
    if (run.lists.fit.empty())
        throwInputError(data.folder, "experiments", "no experiment with weight > 0 to fit");
    const std::vector<std::string> candidates = candidatesOf(current, opt, out.warnings);

    report(stageAt("re-identifying the base model", 0.02));
    const BaseParameters params = baseParametersOf(current);
    const std::vector<std::string>& servo = params.stand;
    Fit reidentified = reidentify(run, current, params);
    out.baseModel = std::move(reidentified.model);
    out.baseProfile = std::move(reidentified.profile);
    const BaseFigures figures = baseFigures(run, candidates, servo, out);

    report(stageAt("comparing the base model with the data", 0.1));
    CompareOptions co;
    co.threads = run.threads;
    const ComparisonResult baseCompare = compareModel(out.baseModel, data, co);
    out.evidence = baseCompare.worstWindows;
    for (const std::string& w : baseCompare.warnings)
        out.warnings.push_back("base model: " + w);

    const std::vector<CandidateTask> tasks =
        makeTasks(run, candidates, servo, figures, out.baseModel, baseCompare);
    if (opt.candidateBackend && !cancelled) {
        if (report(stageAt("fitting " + std::to_string(tasks.size()) + " candidates", 0.15)))
            out.ranking = opt.candidateBackend(tasks);
    } else if (!cancelled) {
        out.ranking = fitHere(run, tasks, elapsed);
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
    refitWinnerOnFloor(run, out);

    // 3. Verdict and explanation.
    out.verdict =
        !out.ranking.empty() && out.ranking[0].significant ? out.ranking[0].effect : "none";
    out.explanation = verdictExplanation(out, baseCompare, data);
    if (const std::string text = undeterminedText(out.baseProfile); !text.empty())
        out.explanation += (out.explanation.empty() ? "" : " ") + text;
    report(stageAt("done", 1.0));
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
    const Json base = sim::freeParameterValues(r.baseModel);
    return {{"verdict", r.verdict},
            {"base_error", r.baseError},
            {"base_heldout", r.baseHeldout},
            {"base_parameters", base},
            {"base_profile", profilesToJson(r.baseProfile)},
            {"ranking", ranking},
            {"explanation", r.explanation},
            {"evidence", evidence},
            {"warnings", r.warnings},
            {"wall_s", r.wall_s},
            {"cancelled", r.cancelled}};
}

} // namespace gs::ident
