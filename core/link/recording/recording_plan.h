#pragma once
// What a recording from the robot plays: the data-set entry it becomes, the measured columns
// it writes and one row of 18 references per control step Tp. Made from a standard
// experiment (ident/standard_experiments.h: rows with references held between control
// steps) or from a gait.
#include "gait/gait.h"
#include "ident/dataset.h"

#include <string>
#include <vector>

namespace gs::link {

struct PlannedExperiment {
    ident::Experiment entry;                  // id, title, file, setup, score, channels, weight
    std::vector<std::string> measuredColumns; // what the recording writes besides t and refs
    std::vector<robot::JointArray> steps_deg; // references per control step
    double duration_s = 0;                    // rows from t = 0 to t = duration_s inclusive
};

/// q1_1 .. q6_3, the trunk pose and the IMU: what a floor experiment records.
std::vector<std::string> floorColumns();

/// The experiment's references at t = k·Tp (k = 0 .. last row's t / Tp); its entry without
/// the table. Throws std::invalid_argument for an experiment without rows.
PlannedExperiment planFromExperiment(const ident::Experiment& experiment,
                                     const std::vector<std::string>& measuredColumns,
                                     double controlPeriod_s);

/// The gait on the floor for `duration_s` (its references per control step), scored by the
/// end position like the verification gaits, weight 0 (held out of identification).
PlannedExperiment planForGait(const gait::Gait& gait, const robot::LegStateTable& table,
                              const std::string& id, double duration_s);

} // namespace gs::link
