#include "evaluation/gait_evaluator.h"

namespace gs::evaluation {

sim::ReferenceSchedule scheduleFor(const gait::Gait& gait, const robot::LegStateTable& table) {
    return [&gait, &table](int index) { return gait.referencesAt(index, table); };
}

GaitEvaluator::GaitEvaluator(const sim::SimModel& model)
    : model_(model), table_(robot::makeLegStateTable(model.robot)),
      sim_(std::make_unique<sim::Simulator>(model_, sim::Setup::Floor)) {}

GaitEvaluation GaitEvaluator::evaluate(const gait::Gait& gait, double duration_s,
                                       double samplePeriod_s) {
    GaitEvaluation e;
    sim::RunOptions options;
    options.duration_s = duration_s;
    options.samplePeriod_s = samplePeriod_s;
    e.run = sim::runSchedule(*sim_, scheduleFor(gait, table_), options);
    e.reasons = e.run.reasons;
    e.gridMinSupportLegs = gait.minSupportLegs();
    if (e.gridMinSupportLegs >= 0 && e.gridMinSupportLegs < options.limits.minSupportLegs)
        e.reasons.push_back("the gait grid has a control step with only " +
                            std::to_string(e.gridMinSupportLegs) + " legs in support");
    e.feasible = e.reasons.empty() && !e.run.cancelled;
    e.fitness = e.feasible ? e.run.speed_mps : e.run.speed_mps - kInfeasiblePenalty_mps;
    return e;
}

} // namespace gs::evaluation
