#include "evaluation/gait_evaluator.h"

#include "common/error.h"

namespace gs::evaluation {

const char* fitnessModeName(FitnessMode mode) {
    return mode == FitnessMode::Paper ? "paper" : "feasible";
}

FitnessMode fitnessModeFromName(const std::string& name, const std::string& key) {
    if (name == "paper")
        return FitnessMode::Paper;
    if (name == "feasible")
        return FitnessMode::Feasible;
    throwInputError("", key, "must be \"paper\" or \"feasible\"", "\"" + name + "\"");
}

double fitnessOf(const sim::RunResult& run, FitnessMode mode) {
    const bool penalised = mode == FitnessMode::Paper ? run.blewUp || run.cancelled : !run.feasible;
    return penalised ? run.speed_mps - kInfeasiblePenalty_mps : run.speed_mps;
}

sim::ReferenceSchedule scheduleFor(const gait::Gait& gait, const robot::LegStateTable& table) {
    return [&gait, &table](int index) { return gait.referencesAt(index, table); };
}

sim::RunOptions runOptionsFor(const gait::Gait& gait, double duration_s, double samplePeriod_s) {
    sim::RunOptions options;
    options.duration_s = duration_s;
    options.samplePeriod_s = samplePeriod_s;
    options.gridMinSupportLegs = gait.minSupportLegs();
    return options;
}

GaitEvaluator::GaitEvaluator(const sim::SimModel& model, FitnessMode mode)
    : model_(model), mode_(mode), table_(robot::makeLegStateTable(model.robot)),
      sim_(std::make_unique<sim::Simulator>(model_, sim::Setup::Floor)) {}

sim::RunResult GaitEvaluator::evaluate(const gait::Gait& gait, double duration_s,
                                       double samplePeriod_s) {
    sim::RunResult r = sim::runSchedule(*sim_, scheduleFor(gait, table_),
                                        runOptionsFor(gait, duration_s, samplePeriod_s));
    r.fitness = fitnessOf(r, mode_);
    return r;
}

} // namespace gs::evaluation
