#pragma once
// The standard experiment set of the studio: the paper's eight identification experiments
// (section 6.2), two verification gaits (weight 0, held out) and the single-joint steps on
// legs 2-6: the same 25 experiments, with the same reference sequences, as the shared
// example data sets. Used to synthesize data from any model and to record from the robot.
#include "ident/dataset.h"
#include "robot/robot.h"

#include <vector>

namespace gs::ident {

/// An experiment definition without measurements: id, title, setup, score, channels,
/// weight, the rows' times and references (held between control steps), and the measured
/// columns a recording of it holds.
struct MeasurementPlan {
    Experiment experiment; // table holds t and refs; measured is empty
    std::vector<std::string> measuredColumns;
};

/// The 25 standard experiments for a robot (leg-state references by its inverse kinematics).
std::vector<MeasurementPlan> standardExperiments(const robot::RobotDescription& robot);

/// Only the paper's eight (exp1..exp8).
std::vector<MeasurementPlan> paperExperiments(const robot::RobotDescription& robot);

} // namespace gs::ident
