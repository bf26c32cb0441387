#include "ident/diagnose.h"
#include "common/error.h"
#include "common/parallel.h"
#include "ident/objective.h"
#include "sim/parameters.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace gs::ident {

namespace {

using ExperimentList = std::vector<const Experiment*>;

enum class Visibility { Stand, Floor, Both };

Visibility visibilityOf(const std::string& effect) {
    if (effect == "soft_floor" || effect == "foot_friction" || effect == "payload")
        return Visibility::Floor;
    if (effect == "weak_servo" || effect == "joint_friction")
        return Visibility::Both;
    return Visibility::Stand;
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

int legOf(const Experiment& e) {
    for (const auto& ch : e.channels)
        if (ch.rfind("foot", 0) == 0 && ch.size() > 4)
            return ch[4] - '1';
    return -1;
}

double sumError(const sim::SimModel& m, const Dataset& data, const ExperimentList& list,
                int threads, bool weighted) {
    if (list.empty())
        return 0;
    double s = 0;
    for (const auto& sc : scoreModel(m, data, list, threads))
        s += weighted ? sc.weighted : sc.error;
    return s;
}

double sumSquares(const std::vector<double>& r) {
    double s = 0;
    for (double v : r)
        s += v * v;
    return s;
}

struct Fit {
    sim::SimModel model;
    double error = 0;
};

/// Fits `names` on `list` from `start`: an optional coarse grid over the first parameter,
/// then Levenberg-Marquardt (Ceres).
Fit fitParameters(const sim::SimModel& start, const Dataset& data,
                  const std::vector<std::string>& names, const ExperimentList& list, int threads,
                  int iterations, const std::vector<double>& grid) {
    Objective f(start, data, names, list, threads);
    std::vector<double> u = f.normalisedStart();
    double best = f.error(u);
    for (double g : grid) {
        std::vector<double> v = u;
        v[0] = f.normalised(0, g);
        const double e = f.error(v);
        if (e < best) {
            best = e;
            u = v;
        }
    }
    if (iterations > 0) {
        const RefineResult r = refineLM(f, u, iterations, {}, false);
        const double e = f.error(r.best);
        if (e < best) {
            best = e;
            u = r.best;
        }
    }
    return {f.modelAt(u), best};
}

std::vector<double> gridFor(const std::string& effect) {
    if (effect == "backlash")
        return {1.0, 3.0, 6.0};
    if (effect == "latency")
        return {10.0, 40.0, 90.0};
    if (effect == "deadband")
        return {0.5, 2.0, 5.0};
    if (effect == "joint_friction")
        return {0.2};
    if (effect == "foot_friction")
        return {0.3, 0.8, 1.5};
    if (effect == "soft_floor")
        return {1500.0};
    if (effect == "payload")
        return {0.4};
    if (effect == "weak_servo")
        return {0.25};
    if (effect == "sensor_offset")
        return {-3.0, 3.0};
    return {};
}

/// The joint a per-joint effect most plausibly sits on, from the base model's residuals.
int pickJoint(const std::string& effect, const ComparisonResult& base, const Dataset& data) {
    std::array<double, robot::kJoints> score{};
    for (size_t i = 0; i < base.experiments.size(); ++i) {
        const Experiment& e = data.experiments[i];
        const bool useIt = effect == "weak_servo" ? e.setup == Setup::Floor : true;
        if (!useIt)
            continue;
        for (int j = 0; j < robot::kJoints; ++j) {
            const std::string name =
                "q" + std::to_string(j / 3 + 1) + "_" + std::to_string(j % 3 + 1);
            const auto res = residualSeries(e, base.replays[i], name);
            double sum = 0, sq = 0;
            int n = 0;
            for (double v : res)
                if (std::isfinite(v)) {
                    sum += v;
                    sq += v * v;
                    ++n;
                }
            if (n == 0)
                continue;
            score[j] += effect == "sensor_offset" ? std::abs(sum / n) : std::sqrt(sq / n);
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

} // namespace

DiagnoseResult diagnose(const sim::SimModel& current, const Dataset& data,
                        const DiagnoseOptions& opt) {
    const auto t0 = std::chrono::steady_clock::now();
    const int threads = opt.threads > 0 ? opt.threads : defaultThreadCount();
    DiagnoseResult out;
    auto report = [&](const std::string& stage, double fraction) {
        if (opt.progress && !opt.progress(stage, fraction))
            out.cancelled = true;
        return !out.cancelled;
    };

    const ExperimentList fit = fitExperiments(data);
    const ExperimentList held = heldOutExperiments(data);
    const ExperimentList stand =
        select(fit, [](const Experiment& e) { return e.setup == Setup::Stand; });
    const ExperimentList floor =
        select(fit, [](const Experiment& e) { return e.setup == Setup::Floor; });
    const ExperimentList foldA = select(stand, [](const Experiment& e) {
        int l = legOf(e);
        return l >= 0 && l < 3;
    });
    const ExperimentList foldB = select(stand, [](const Experiment& e) { return legOf(e) >= 3; });
    if (fit.empty())
        throwInputError(data.folder, "experiments", "no experiment with weight > 0 to fit");

    // 1. Re-identify the current model: servo (and enabled effects) on the stand, trunk mass
    //    on the floor.
    report("re-identifying the base model", 0.02);
    std::vector<std::string> servo = {"k", "omega_max"};
    for (const auto& e : sim::enabledEffects(current))
        for (const auto& p : sim::findEffect(e)->parameters)
            servo.push_back(p);
    sim::SimModel base = current;
    if (!stand.empty())
        base = fitParameters(base, data, servo, stand, threads, opt.refineIterations, {}).model;
    if (!floor.empty() && !out.cancelled)
        base = fitParameters(base, data, {"trunk_mass"}, floor, threads, 2, {}).model;
    out.baseModel = base;
    out.baseError = sumError(base, data, fit, threads, true);
    out.baseHeldout = sumError(base, data, held, threads, false);
    // cross-validation of the base servo fit between the two sides' stand experiments
    auto crossValidate = [&](const sim::SimModel& m, const std::vector<std::string>& names) {
        if (foldA.empty() || foldB.empty())
            return 0.0;
        const Fit a = fitParameters(m, data, names, foldA, threads, opt.refineIterations, {});
        const Fit b = fitParameters(m, data, names, foldB, threads, opt.refineIterations, {});
        return sumError(a.model, data, foldB, threads, true) +
               sumError(b.model, data, foldA, threads, true);
    };
    const double baseCv = crossValidate(base, servo);

    report("comparing the base model with the data", 0.1);
    CompareOptions co;
    co.threads = threads;
    const ComparisonResult baseCompare = compareModel(base, data, co);
    out.evidence = baseCompare.worstWindows;

    // 2. Each candidate: add it, fit it on the experiments that can see it.
    std::vector<std::string> candidates = opt.candidates;
    if (candidates.empty())
        for (const auto& e : sim::allEffects())
            if (!sim::effectEnabled(current, e.name))
                candidates.push_back(e.name);
    for (size_t c = 0; c < candidates.size() && !out.cancelled; ++c) {
        const std::string& effect = candidates[c];
        const sim::EffectInfo* info = sim::findEffect(effect);
        if (!info)
            throwInputError("", "candidates", "unknown effect", effect);
        if (!report("fitting candidate " + effect,
                    0.15 + 0.8 * static_cast<double>(c) / candidates.size()))
            break;
        CandidateResult r;
        r.effect = effect;
        sim::SimModel start = base;
        sim::setEffectEnabled(start, effect, true);
        for (const auto& p : info->parameters)
            sim::setParameter(start, p, sim::parameterInfo(p).defaultValue);
        if (effect == "weak_servo" || effect == "sensor_offset") {
            const int joint = pickJoint(effect, baseCompare, data);
            (effect == "weak_servo" ? start.effects.weakServo.joint
                                    : start.effects.sensorOffset.joint) = joint;
            r.joint = sim::jointName(joint);
        }
        const Visibility vis = visibilityOf(effect);
        ExperimentList on = vis == Visibility::Stand   ? stand
                            : vis == Visibility::Floor ? floor
                                                       : fit;
        if (on.empty()) {
            r.note = "no experiment in this data set can see it";
            out.ranking.push_back(r);
            continue;
        }
        r.fitExperiments = ids(on);
        std::vector<std::string> names = info->parameters;
        if (vis == Visibility::Stand)
            names.insert(names.end(), servo.begin(), servo.end());
        // floor experiments cost ~10x the stand ones: fewer refinement steps there
        const int iterations =
            vis == Visibility::Stand ? opt.refineIterations : std::min(opt.refineIterations, 3);
        const Fit fitted =
            fitParameters(start, data, names, on, threads, iterations, gridFor(effect));
        r.model = fitted.model;
        r.parameters = names;
        for (const auto& p : names)
            r.values[p] = sim::getParameter(r.model, p);
        r.errorBefore = sumError(base, data, on, threads, true);
        r.errorAfter = fitted.error;
        r.heldoutBefore = out.baseHeldout;
        r.heldoutAfter = sumError(r.model, data, held, threads, false);
        // BIC on the least-squares residuals of the fit experiments
        const Objective before(base, data, {}, on, threads), after(r.model, data, {}, on, threads);
        const std::vector<double> r0 = before.residuals({}), r1 = after.residuals({});
        const double n = static_cast<double>(r0.size());
        const double k = static_cast<double>(info->parameters.size());
        r.deltaBic =
            n * std::log(std::max(sumSquares(r1), 1e-30) / std::max(sumSquares(r0), 1e-30)) +
            k * std::log(n);
        // held-out improvement: verification gaits, and the stand cross-validation
        const double rHeld = r.heldoutBefore > 0 ? 1.0 - r.heldoutAfter / r.heldoutBefore : 0.0;
        double rCv = 0;
        if (vis == Visibility::Stand && baseCv > 0) {
            const double cv = crossValidate(start, names);
            rCv = 1.0 - cv / baseCv;
            std::ostringstream s;
            s.precision(3);
            s << "stand cross-validation error " << baseCv << " -> " << cv;
            r.note = s.str();
        }
        const double rFit = r.errorBefore > 0 ? 1.0 - r.errorAfter / r.errorBefore : 0.0;
        r.score = vis == Visibility::Stand && !held.empty() ? 0.5 * (rHeld + rCv)
                  : vis == Visibility::Stand                ? rCv
                  : held.empty()                            ? rFit
                                                            : rHeld;
        r.significant = r.score >= 0.2 && rFit >= 0.1 && r.deltaBic < -10;
        out.ranking.push_back(r);
    }
    std::stable_sort(out.ranking.begin(), out.ranking.end(),
                     [](const CandidateResult& a, const CandidateResult& b) {
                         if (a.significant != b.significant)
                             return a.significant;
                         return a.score > b.score;
                     });

    // The winner of a stand fit is re-identified once more on the floor (trunk mass), as the
    // base model was, before its held-out error is taken.
    if (!out.ranking.empty() && out.ranking[0].significant && !floor.empty() && !out.cancelled &&
        visibilityOf(out.ranking[0].effect) == Visibility::Stand) {
        report("re-identifying " + out.ranking[0].effect + " on the floor", 0.95);
        CandidateResult& best = out.ranking[0];
        best.model = fitParameters(best.model, data, {"trunk_mass"}, floor, threads, 2, {}).model;
        best.values["trunk_mass"] = sim::getParameter(best.model, "trunk_mass");
        best.heldoutAfter = sumError(best.model, data, held, threads, false);
    }

    // 3. Verdict and explanation.
    std::ostringstream ex;
    ex.precision(3);
    if (!out.ranking.empty() && out.ranking[0].significant) {
        const CandidateResult& best = out.ranking[0];
        out.verdict = best.effect;
        int reversing = 0, saturated = 0;
        for (const auto& w : out.evidence) {
            reversing += !w.reversing.empty();
            saturated += !w.saturated.empty();
        }
        const double shareHeld =
            best.heldoutBefore > 0 ? 1 - best.heldoutAfter / best.heldoutBefore : 0;
        const double shareFit = best.errorBefore > 0 ? 1 - best.errorAfter / best.errorBefore : 0;
        if (best.effect == "backlash" && reversing > 0)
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
    } else {
        out.verdict = "none";
        ex << "No candidate effect improves the held-out error significantly";
        if (!out.ranking.empty())
            ex << " (best: " << out.ranking[0].effect << ", score " << out.ranking[0].score << ")";
        int adequate = 0;
        for (const auto& t : baseCompare.residualTests)
            adequate += t.adequate();
        ex << "; " << adequate << " of " << baseCompare.residualTests.size()
           << " residual channels pass the whiteness and cross-correlation tests.";
    }
    out.explanation = ex.str();
    report("done", 1.0);
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
                           {"delta_bic", c.deltaBic},
                           {"score", c.score},
                           {"significant", c.significant},
                           {"note", c.note}});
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
