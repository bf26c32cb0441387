#include "ident/bench_diagnose.h"

#include "common/error.h"
#include "common/units.h"
#include "ident/bench_diagnose_terms.h"
#include "sim/effects/servo_friction.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

namespace gs::ident {

namespace {

using bench::Term;

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The parameters a model's fit refits: the servo law's and those of every term it has.
std::vector<std::string> modelParameters(const sim::BenchModel& m) {
    std::vector<std::string> out = bench::servoLawParameters(m);
    const std::set<std::string> present = bench::presentTerms(m);
    for (const Term& t : bench::allTerms())
        if (present.count(t.name))
            for (const auto& p : bench::termParameters(t))
                out.push_back(p);
    return out;
}

BenchFitResult fit(const sim::BenchModel& m, const Dataset& data,
                   const std::vector<std::string>& parameters, int evaluations,
                   const BenchDiagnoseOptions& d) {
    BenchFitOptions o;
    o.parameters = parameters;
    o.maxEvaluations = evaluations;
    o.threads = d.threads;
    o.holdOut = d.holdOut;
    return identifyBench(m, data, o);
}

/// The candidate's error is below the current one by at least minRelativeGain of it.
bool gainsShare(double candidate, double current, const BenchDiagnoseOptions& o) {
    return candidate < current * (1 - o.minRelativeGain);
}

bool significant(double candidate, double current, const BenchDiagnoseOptions& o) {
    return gainsShare(candidate, current, o) && current - candidate >= o.minGain_rad;
}

/// A load Stribeck term is the Stribeck curve times the load: identified without the term, the
/// curve's own rest friction took up what it could of it. True when t is that term and the
/// model has the curve.
bool takesOverTheCurve(const Term& t, const sim::BenchModel& model) {
    return t.effect == &sim::loadStribeckEffect() &&
           bench::presentTerms(model).count(sim::stribeckEffect().name());
}

/// The parameters refitted beside a candidate's own: the servo law's and, for a friction law,
/// the Coulomb and viscous friction already in the model, which took up what of the missing
/// law they could when the model was identified without it (held at those values, a load
/// friction's fit stays near its start), and for a load Stribeck term the Stribeck curve's
/// (takesOverTheCurve). Not the other friction terms' (a drive asymmetry's, the curve's for
/// other laws): in the nine dimensions and more that would make, a candidate's short fit gets
/// less far than without them.
std::vector<std::string> candidateBase(const Term& t, const sim::BenchModel& model) {
    std::vector<std::string> out = bench::servoLawParameters(model);
    const auto add = [&](const sim::Effect& e) {
        for (const auto& p : bench::termParameters(*bench::findTerm(e.name())))
            out.push_back(p);
    };
    const sim::Effect& base = sim::coulombViscousEffect();
    if (t.effect && t.effect != &base && bench::presentTerms(model).count(base.name()))
        add(base);
    if (takesOverTheCurve(t, model))
        add(sim::stribeckEffect());
    return out;
}

/// `model` with the term added at the point of its start grid where the fit experiments'
/// error is lowest (one replay of them per point): a friction law's size is not known
/// beforehand, and a candidate's short Nelder-Mead fit does not travel from a load friction of
/// 0.02 to one of 0.6.
sim::BenchModel withTermAtBestStart(const Term& t, const sim::BenchModel& model,
                                    const Dataset& fitData, const BenchDiagnoseOptions& o) {
    sim::BenchModel best = model;
    bench::addTerm(t, best);
    const sim::StartGrid grid = t.effect ? t.effect->startGrid(false) : sim::StartGrid{};
    if (grid.size() < 2)
        return best;
    double bestError = compareBench(best, fitData, o.threads).angleMae_rad;
    // A load Stribeck term is also tried with the Stribeck curve's own rest friction at 0
    // (handed over to it): beside that rest friction, any load Stribeck term only adds friction.
    const sim::Effect& curve = sim::stribeckEffect();
    for (int zeroCurve = 0; zeroCurve <= (takesOverTheCurve(t, model) ? 1 : 0); ++zeroCurve)
        for (size_t k = zeroCurve ? 0 : 1; k < grid.size(); ++k) {
            sim::BenchModel m = model;
            bench::addTerm(t, m);
            sim::EffectSettings& settings = sim::benchEffectSettings(m, t.name);
            for (size_t i = 0; i < grid[k].size() && i < settings.values.size(); ++i)
                settings.values[i] = grid[k][i];
            if (zeroCurve)
                sim::benchEffectSettings(m, curve.name()).values[0] = 0;
            const double e = compareBench(m, fitData, o.threads).angleMae_rad;
            if (e < bestError) {
                bestError = e;
                best = std::move(m);
            }
        }
    return best;
}

/// Fits `start` (the model with term t) with t's parameters and candidateBase's.
BenchCandidateResult fitCandidate(const Term& t, const sim::BenchModel& model,
                                  const sim::BenchModel& start, const Dataset& data,
                                  int evaluations, const BenchDiagnoseOptions& o,
                                  sim::BenchModel& fitted) {
    const std::vector<std::string> own = bench::termParameters(t);
    std::vector<std::string> params = candidateBase(t, model);
    params.insert(params.end(), own.begin(), own.end());
    const BenchFitResult r = fit(start, data, params, evaluations, o);
    fitted = r.model;
    BenchCandidateResult c;
    c.name = t.name;
    c.physics = t.physics;
    for (const auto& p : r.parameters)
        if (std::find(own.begin(), own.end(), p.name) != own.end())
            c.parameters.push_back(p);
    c.fit_rad = r.fitAfter_rad;
    c.heldOut_rad = r.heldOutAfter_rad;
    return c;
}

BenchCandidateResult tryTerm(const Term& t, const sim::BenchModel& model, const Dataset& data,
                             const Dataset& fitData, const BenchDiagnoseOptions& o,
                             sim::BenchModel& fitted) {
    return fitCandidate(t, model, withTermAtBestStart(t, model, fitData, o), data,
                        o.candidateEvaluations, o, fitted);
}

/// Absolute angle error per row [rad] of one replay.
std::vector<double> absoluteErrors(const Experiment& e, const BenchReplay& r) {
    const auto& measured = e.table.column(angleColumnName(0));
    std::vector<double> out(measured.size(), std::nan(""));
    for (size_t i = 0; i < measured.size() && i < r.simulated_deg.size(); ++i)
        if (!std::isnan(measured[i]))
            out[i] = std::abs(r.simulated_deg[i] - measured[i]) * kRadPerDeg;
    return out;
}

void describeWindow(const Experiment& e, size_t i0, size_t i1, BenchEvidenceWindow& w) {
    const auto& t = e.table.t_s;
    const auto& q = e.table.column(angleColumnName(0));
    const auto* enable =
        e.table.has(kBenchTorqueEnable) ? &e.table.column(kBenchTorqueEnable) : nullptr;
    double lastRate = 0;
    for (size_t i = i0 + 1; i < i1; ++i) {
        const double dt = t[i] - t[i - 1];
        const double goalRate = (e.table.refs_deg[i][0] - e.table.refs_deg[i - 1][0]) / dt;
        w.maxGoalRate_rad_s = std::max(w.maxGoalRate_rad_s, std::abs(goalRate) * kRadPerDeg);
        const double rate = (q[i] - q[i - 1]) / dt;
        if (std::abs(rate) > 5.0) { // deg/s: above the encoder's noise
            w.reversals += lastRate * rate < 0;
            lastRate = rate;
        }
        w.torqueOff = w.torqueOff || (enable && (*enable)[i] < 0.5);
    }
}

/// The window (options.window_s, half-overlapping) of a held-out experiment where the new
/// model lowers the summed absolute error most.
BenchEvidenceWindow evidence(const sim::BenchModel& before, const sim::BenchModel& after,
                             const Dataset& held, const BenchDiagnoseOptions& o) {
    const BenchComparison a = compareBench(before, held, o.threads);
    const BenchComparison b = compareBench(after, held, o.threads);
    BenchEvidenceWindow best;
    double bestGain = -1;
    for (size_t k = 0; k < held.experiments.size(); ++k) {
        const Experiment& e = held.experiments[k];
        const std::vector<double> ea = absoluteErrors(e, a.replays[k]);
        const std::vector<double> eb = absoluteErrors(e, b.replays[k]);
        const auto& t = e.table.t_s;
        for (size_t i0 = 0; i0 < t.size();) {
            size_t i1 = i0;
            double sa = 0, sb = 0;
            int n = 0;
            for (; i1 < t.size() && t[i1] < t[i0] + o.window_s; ++i1)
                if (!std::isnan(ea[i1]) && !std::isnan(eb[i1])) {
                    sa += ea[i1];
                    sb += eb[i1];
                    ++n;
                }
            if (n > 0 && sa - sb > bestGain) {
                bestGain = sa - sb;
                best = {e.id, t[i0], t[i1 - 1], sa / n, sb / n, 0, 0, false};
                describeWindow(e, i0, i1, best);
            }
            size_t next = i0;
            while (next < t.size() && t[next] < t[i0] + o.window_s / 2)
                ++next;
            if (i1 >= t.size())
                break;
            i0 = std::max(next, i0 + 1);
        }
    }
    return best;
}

std::string explain(const BenchCandidateResult& c, const BenchDiagnoseStep& s) {
    std::ostringstream out;
    out.precision(4);
    out << c.physics;
    if (!c.parameters.empty()) {
        out << " (";
        for (size_t i = 0; i < c.parameters.size(); ++i) {
            // the value the model keeps: the re-identification's, where it has the parameter
            const auto refit =
                std::find_if(s.parameters.begin(), s.parameters.end(),
                             [&](const auto& p) { return p.name == c.parameters[i].name; });
            const BenchFitParameter& p = refit != s.parameters.end() ? *refit : c.parameters[i];
            out << (i ? ", " : "") << p.name << " = " << p.value << " " << p.unit;
        }
        out << ")";
    }
    const double gain = 100 * (1 - s.heldOutAfter_rad / s.heldOutBefore_rad);
    out << ": the held-out angle error falls from " << s.heldOutBefore_rad << " to "
        << s.heldOutAfter_rad << " rad (" << std::lround(gain) << " % less). ";
    const BenchEvidenceWindow& w = s.window;
    out << "The improvement concentrates in " << w.experiment << ", t = " << w.t0_s << " .. "
        << w.t1_s << " s (error " << w.before_rad << " -> " << w.after_rad << " rad there";
    if (w.maxGoalRate_rad_s > 0.01)
        out << "; the goal moves at up to " << w.maxGoalRate_rad_s << " rad/s";
    else
        out << "; the goal holds still";
    if (w.reversals > 0)
        out << ", the pendulum reverses " << w.reversals << (w.reversals == 1 ? " time" : " times");
    if (w.torqueOff)
        out << ", the torque is switched off";
    out << ").";
    return out.str();
}

} // namespace

std::vector<std::string> benchCandidateNames() {
    std::vector<std::string> out;
    for (const Term& t : bench::allTerms())
        out.push_back(t.name);
    return out;
}

namespace {

/// Where the loop stands, for the progress callback: fits done, the step, the held-out error.
struct LoopProgress {
    const ProgressCallback& callback;
    int64_t fits = 0;
    int step = 0; // 0: the start model's fit

    /// Reports the fit about to start (`within`: the share of the current step done);
    /// false: cancel.
    bool next(const std::string& stage, double within, double heldOut_rad) {
        Progress p;
        p.stage = stage;
        p.done = fits++;
        // The number of steps is not known: each step is taken as half of what remains.
        p.fraction = 1.0 - std::pow(0.5, step + within);
        p.best = heldOut_rad;
        return reportProgress(callback, p);
    }
};

/// The significant candidate with the fewest parameters whose held-out error is within
/// minRelativeGain of the best's moves to the front: a law that nests another (drive_asymmetry
/// holds load_friction as μm = μe) fits at least as well with its extra parameters, and a gain
/// the loop would not call significant does not pay for them.
void preferSimplerTie(std::vector<std::pair<BenchCandidateResult, sim::BenchModel>>& ranked,
                      const BenchDiagnoseOptions& o) {
    if (ranked.empty() || !ranked.front().first.significant)
        return;
    const double best = ranked.front().first.heldOut_rad;
    size_t pick = 0;
    for (size_t k = 1; k < ranked.size(); ++k) {
        const BenchCandidateResult& c = ranked[k].first;
        if (c.significant && c.heldOut_rad <= best * (1 + o.minRelativeGain) &&
            c.parameters.size() < ranked[pick].first.parameters.size())
            pick = k;
    }
    std::rotate(ranked.begin(), ranked.begin() + static_cast<long>(pick),
                ranked.begin() + static_cast<long>(pick) + 1);
}

/// The second round: the best o.refineCandidates of `tried` (sorted) that gain
/// o.minRelativeGain fitted on from where their short fit stopped. False: cancelled.
bool refine(std::vector<std::pair<BenchCandidateResult, sim::BenchModel>>& tried,
            const sim::BenchModel& model, double heldOut, const Dataset& data,
            const BenchDiagnoseOptions& o, LoopProgress& progress, double within) {
    if (o.refineEvaluations <= 0)
        return true;
    const size_t n = std::min(tried.size(), static_cast<size_t>(std::max(0, o.refineCandidates)));
    for (size_t k = 0; k < n; ++k) {
        auto& [c, fitted] = tried[k];
        if (!gainsShare(c.heldOut_rad, heldOut, o))
            break;
        if (!progress.next("refining " + c.name, within, heldOut))
            return false;
        const Term& t = *bench::findTerm(c.name);
        sim::BenchModel refined;
        BenchCandidateResult r =
            fitCandidate(t, model, fitted, data, o.refineEvaluations, o, refined);
        r.significant = significant(r.heldOut_rad, heldOut, o);
        for (size_t i = 0; i < r.parameters.size() && i < c.parameters.size(); ++i)
            r.parameters[i].start = c.parameters[i].start; // where the first round started
        c = std::move(r);
        fitted = std::move(refined);
    }
    return true;
}

/// One step: every addable candidate fitted and ranked; the winner added and re-identified.
/// Returns false when the progress callback cancelled (the model left as it was).
bool runStep(sim::BenchModel& model, double& heldOut, double& fitError, const Dataset& data,
             const Dataset& fitData, const Dataset& held, const BenchDiagnoseOptions& o,
             LoopProgress& progress, BenchDiagnoseStep& step) {
    const auto t0 = std::chrono::steady_clock::now();
    step.heldOutBefore_rad = step.heldOutAfter_rad = heldOut;
    step.fitBefore_rad = step.fitAfter_rad = fitError;
    const std::set<std::string> present = bench::presentTerms(model);
    std::vector<const Term*> terms;
    for (const Term& t : bench::allTerms()) {
        const bool wanted =
            o.candidates.empty() ||
            std::find(o.candidates.begin(), o.candidates.end(), t.name) != o.candidates.end();
        if (wanted && bench::addable(t, present))
            terms.push_back(&t);
    }
    std::vector<std::pair<BenchCandidateResult, sim::BenchModel>> tried;
    for (const Term* term : terms) {
        const Term& t = *term;
        const double within = static_cast<double>(tried.size()) / (terms.size() + 1.0);
        if (!progress.next("candidate " + t.name, within, heldOut))
            return false;
        sim::BenchModel fitted;
        BenchCandidateResult c = tryTerm(t, model, data, fitData, o, fitted);
        c.significant = significant(c.heldOut_rad, heldOut, o);
        tried.push_back({c, fitted});
    }
    const auto byHeldOut = [](const auto& a, const auto& b) {
        return a.first.heldOut_rad < b.first.heldOut_rad;
    };
    std::stable_sort(tried.begin(), tried.end(), byHeldOut);
    // between the last candidate's share of the step and the re-identification's
    if (!refine(tried, model, heldOut, data, o, progress,
                (terms.size() - 0.5) / (terms.size() + 1.0)))
        return false;
    std::stable_sort(tried.begin(), tried.end(), byHeldOut);
    const std::optional<BenchCandidateResult> lowest =
        tried.empty() ? std::nullopt : std::optional(tried.front().first);
    preferSimplerTie(tried, o);
    for (const auto& [c, m] : tried)
        step.ranking.push_back(c);
    if (tried.empty() || !tried.front().first.significant) {
        step.added = "none";
        step.wall_s = since(t0);
        return true;
    }
    const BenchCandidateResult& winner = tried.front().first;
    if (!progress.next("re-identifying with " + winner.name, terms.size() / (terms.size() + 1.0),
                       heldOut))
        return false;
    const sim::BenchModel& candidate = tried.front().second;
    BenchFitResult refit = fit(candidate, data, modelParameters(candidate), o.refitEvaluations, o);
    // The full refit starts from the candidate's fit; should it end worse on the held-out
    // experiments (Nelder-Mead in more dimensions), the candidate's own fit stays.
    const bool keepRefit = refit.heldOutAfter_rad <= winner.heldOut_rad;
    const sim::BenchModel next = keepRefit ? refit.model : candidate;
    step.added = winner.name;
    step.parameters = refit.parameters;
    if (!keepRefit) // the refit started from the candidate: its start values are the candidate's
        for (auto& p : step.parameters)
            p.value = p.start;
    step.heldOutAfter_rad = keepRefit ? refit.heldOutAfter_rad : winner.heldOut_rad;
    step.fitAfter_rad = keepRefit ? refit.fitAfter_rad : winner.fit_rad;
    step.window = evidence(model, next, held, o);
    step.explanation = explain(winner, step);
    if (lowest && lowest->name != winner.name) {
        std::ostringstream tie;
        tie.precision(4);
        tie << " " << lowest->name << " fits the held-out logs "
            << std::lround(1000 * (1 - lowest->heldOut_rad / winner.heldOut_rad)) / 10.0
            << " % better (" << lowest->heldOut_rad << " against " << winner.heldOut_rad
            << " rad) with " << lowest->parameters.size() - winner.parameters.size()
            << " more parameters, less than the " << std::lround(100 * o.minRelativeGain)
            << " % a candidate must gain: the simpler law is named.";
        step.explanation += tie.str();
    }
    model = next;
    heldOut = step.heldOutAfter_rad;
    fitError = step.fitAfter_rad;
    step.wall_s = since(t0);
    return true;
}

} // namespace

BenchDiagnoseResult diagnoseBench(const sim::BenchModel& start, const Dataset& data,
                                  const BenchDiagnoseOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& name : o.candidates)
        if (!bench::findTerm(name))
            throwInputError("", "--candidates", "not a bench diagnosis candidate", name);
    BenchDiagnoseResult r;
    if (!isBenchDataset(data))
        throwInputError(data.folder, "experiments", "a bench diagnosis needs bench experiments");
    benchSplit(data, r.fitIds, r.heldOutIds, o.holdOut);
    if (r.heldOutIds.empty() || r.fitIds.empty())
        throwInputError(data.folder, "experiments",
                        "a bench diagnosis needs fit and held-out experiments (held out: weight "
                        "0, or kp 12 or 32, or what --hold-out names)",
                        benchHoldOutText(o.holdOut));
    LoopProgress progress{o.progress};
    if (!progress.next("identifying the start model", 0, std::nan(""))) {
        r.start = r.model = start;
        r.cancelled = true;
        r.wall_s = since(t0);
        return r;
    }
    r.startFit = fit(start, data, modelParameters(start), o.refitEvaluations, o);
    r.start = r.startFit.model;
    const Dataset held = data.subset(r.heldOutIds), fitData = data.subset(r.fitIds);
    sim::BenchModel model = r.start;
    double heldOut = r.startFit.heldOutAfter_rad, fitError = r.startFit.fitAfter_rad;
    for (int k = 0; k < o.maxSteps; ++k) {
        progress.step = k;
        BenchDiagnoseStep step;
        if (!runStep(model, heldOut, fitError, data, fitData, held, o, progress, step)) {
            r.cancelled = true;
            break;
        }
        r.steps.push_back(std::move(step));
        if (r.steps.back().added == "none")
            break;
    }
    r.model = model;
    r.wall_s = since(t0);
    return r;
}

} // namespace gs::ident
