// One candidate of a diagnosis: the effect added to the base model, fitted on the experiments
// that can see it, and judged on held-out data (diagnose.h).
#include "ident/diagnose.h"
#include "ident/diagnose_fit.h"
#include "sim/parameters.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace gs::ident {

namespace {

using namespace diagnosis;

/// A candidate must remove at least this share of the error on its fit experiments.
constexpr double kMinFitGain = 0.1;

/// The compass search's budget per parameter of an effect fitted that way (sim::FitSearch).
constexpr int kCompassEvaluations = 12;

bool significant(const CandidateResult& r, double rFit) {
    return r.score >= 0.2 && rFit >= kMinFitGain && r.deltaBic < -10;
}

/// The base model with the effect on at its defaults (on the task's joint, if it has one).
sim::SimModel startModel(const CandidateTask& task, const sim::Effect& effect, CandidateResult& r) {
    sim::SimModel start = task.base;
    sim::setEffectEnabled(start, effect.name(), true);
    for (const auto& p : sim::findEffect(effect.name())->parameters)
        sim::setParameter(start, p, sim::parameterInfo(p).defaultValue);
    if (effect.description().joints == sim::JointSelector::One) {
        sim::setEffectJoint(start, effect.name(), task.joint);
        r.joint = sim::jointName(task.joint);
    }
    return start;
}

/// The parameters fitted: the effect's, with the servo's for a stand effect that acts on the
/// motion, and the base parameters it is fitted with in the all-channel measure.
std::vector<std::string> fitNames(const CandidateTask& task, const sim::DiagnosisHints& hints) {
    std::vector<std::string> names = sim::findEffect(task.effect)->parameters;
    if (hints.setups == sim::Setups::Stand && !hints.measurementOnly)
        names.insert(names.end(), task.servo.begin(), task.servo.end());
    if (task.measure == ErrorMeasure::AllChannels)
        names.insert(names.end(), hints.fittedWithAllChannels.begin(),
                     hints.fittedWithAllChannels.end());
    return names;
}

/// An effect on what is measured only: its held-out error is that of its own channel (an
/// offset fitted on the stand must predict the offset of the same sensor in gaits on the
/// floor, whatever else the model still gets wrong there). A leg-wise cross-validation cannot
/// test a one-joint effect (the other side's fold never sees that joint); the verification
/// gaits, which measure every joint, do.
void judgeOnOwnChannel(const CandidateTask& task, const Dataset& data, const Lists& lists,
                       int threads, double rFit, CandidateResult& r) {
    if (!lists.held.empty()) {
        const std::string column = angleColumnName(task.joint);
        r.heldoutBefore = channelError(task.base, data, lists.held, threads, column);
        r.heldoutAfter = channelError(r.model, data, lists.held, threads, column);
        std::ostringstream s;
        s.precision(3);
        s << "held-out: " << column << " on the verification gaits, mean square " << r.heldoutBefore
          << " -> " << r.heldoutAfter << " deg^2";
        r.note = s.str();
    }
    r.score = r.heldoutBefore > 0 ? 1.0 - r.heldoutAfter / r.heldoutBefore : rFit;
    r.significant = significant(r, rFit);
}

/// Held-out improvement: the verification gaits, and for a stand effect the stand
/// cross-validation.
void judgeOnHeldout(const CandidateTask& task, const Dataset& data, const Lists& lists, int threads,
                    const sim::SimModel& start, double rFit, CandidateResult& r) {
    const bool stand = effectOf(task.effect).description().diagnosis.setups == sim::Setups::Stand;
    const double rHeld = r.heldoutBefore > 0 ? 1.0 - r.heldoutAfter / r.heldoutBefore : 0.0;
    double rCv = 0;
    if (stand && task.baseCv > 0) {
        const double cv =
            crossValidate(start, r.parameters, data, lists, threads, task.refineIterations);
        rCv = 1.0 - cv / task.baseCv;
        std::ostringstream s;
        s.precision(3);
        s << "stand cross-validation error " << task.baseCv << " -> " << cv;
        r.note = s.str();
    }
    r.score = stand && !lists.held.empty() ? 0.5 * (rHeld + rCv)
              : stand                      ? rCv
              : lists.held.empty()         ? rFit
                                           : rHeld;
    r.significant = significant(r, rFit);
}

} // namespace

CandidateResult fitCandidate(const CandidateTask& task, const Dataset& data, int threads) {
    const auto started = std::chrono::steady_clock::now();
    const Lists lists = listsOf(data);
    const sim::Effect& effect = effectOf(task.effect);
    const sim::DiagnosisHints& hints = effect.description().diagnosis;
    CandidateResult r;
    r.effect = task.effect;
    auto finish = [&]() -> CandidateResult& {
        r.wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return r;
    };
    const sim::SimModel start = startModel(task, effect, r);
    const ExperimentList& on = listFor(lists, hints.setups);
    if (on.empty()) {
        r.note = "no experiment in this data set can see it";
        return finish();
    }
    r.fitExperiments = ids(on);
    const std::vector<std::string> names = fitNames(task, hints);
    // floor experiments cost ~10x the stand ones: fewer refinement steps there
    const int iterations = hints.setups == sim::Setups::Stand ? task.refineIterations
                                                              : std::min(task.refineIterations, 3);
    const Measure measure{task.measure, task.noise};
    r.measure = task.measure;
    const Grid grid = gridFor(task.effect, measure.kind);
    const Fit fitted =
        hints.search == sim::FitSearch::Compass
            ? searchParameters(start, data, names, on, threads,
                               kCompassEvaluations * static_cast<int>(names.size()), grid, measure)
            : fitParameters(start, data, names, on, threads, iterations, grid, measure);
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
    if (!hints.measurementOnly)
        r.heldoutAfter = heldoutError(r.model, data, lists.held, threads, measure);
    // BIC on the least-squares residuals of the fit experiments
    const double n = static_cast<double>(baseResiduals.size());
    const double k = static_cast<double>(effect.description().parameters.size());
    r.deltaBic = n * std::log(std::max(sumSquares(fitted.residuals), 1e-30) /
                              std::max(sumSquares(baseResiduals), 1e-30)) +
                 k * std::log(n);
    if (hints.measurementOnly)
        judgeOnOwnChannel(task, data, lists, threads, rFit, r);
    else
        judgeOnHeldout(task, data, lists, threads, start, rFit, r);
    return finish();
}

} // namespace gs::ident
