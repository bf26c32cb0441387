#pragma once
// The experiment plans `gaitstudio-cli robot record --experiments NAME` runs. "paper": the
// paper's eight identification experiments (section 6.2), the two verification gaits and the
// single-joint steps on legs 2-6, 25 in all, with the ids, titles, setups, scores, channels
// and weights of shared/data/baseline-example and the same reference sequences (one row of 18
// references per control step Tp = 0.1 s).
#include "ident/dataset.h"
#include "link/recording/recording_plan.h"
#include "robot/robot.h"

#include <string>
#include <vector>

namespace gs::cli {

using link::PlannedExperiment;

/// The plan named `name` ("paper") for `robot`; `only` (ids, empty = all) selects a subset in
/// plan order. Throws gs::InputError for an unknown name or id.
std::vector<PlannedExperiment> experimentPlan(const std::string& name,
                                              const robot::RobotDescription& robot,
                                              const std::vector<std::string>& only = {});

/// The 25 standard experiments (ident::standardExperiments) as recording plans: the "paper"
/// plan of `robot record --experiments paper`. ident::paperExperiments is the paper's own 8.
std::vector<PlannedExperiment> standardRecordingPlans(const robot::RobotDescription& robot);

} // namespace gs::cli
