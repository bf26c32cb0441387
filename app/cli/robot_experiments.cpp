#include "robot_experiments.h"

#include "common/error.h"
#include "ident/standard_experiments.h"

#include <algorithm>

namespace gs::cli {

std::vector<PlannedExperiment> standardRecordingPlans(const robot::RobotDescription& robot) {
    // The engine's standard set (the one synthesize and the Robot panel use), as plans of one
    // row of references per control step.
    std::vector<PlannedExperiment> plan;
    for (const ident::MeasurementPlan& e : ident::standardExperiments(robot))
        plan.push_back(
            link::planFromExperiment(e.experiment, e.measuredColumns, robot.controlPeriod_s));
    return plan;
}

std::vector<PlannedExperiment> experimentPlan(const std::string& name,
                                              const robot::RobotDescription& robot,
                                              const std::vector<std::string>& only) {
    if (name != "paper")
        throwInputError("", "--experiments", "unknown experiment plan; known: paper", name);
    std::vector<PlannedExperiment> plan = standardRecordingPlans(robot);
    if (only.empty())
        return plan;
    for (const std::string& id : only)
        if (std::none_of(plan.begin(), plan.end(), [&](const auto& p) { return p.entry.id == id; }))
            throwInputError("", "--only", "no experiment of that id in the plan \"" + name + "\"",
                            id);
    std::erase_if(plan, [&](const PlannedExperiment& p) {
        return std::find(only.begin(), only.end(), p.entry.id) == only.end();
    });
    return plan;
}

} // namespace gs::cli
