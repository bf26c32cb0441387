#pragma once
// Records one planned experiment from a robot into a data set folder, row by row as the link
// delivers it (ident::ExperimentRecorder): STOP, the setup (SET_SETUP on a simulated robot, or
// the operator with --manual-setup), a rest in the neutral pose, then the references streamed
// at 10 Hz. t = 0 is the first FEEDBACK that applied the first reference; each row carries
// the references the robot applied (FEEDBACK.refSeq). A link lost on the way keeps the rows
// that arrived; the experiment stays marked incomplete.
#include "robot_experiments.h"
#include "robot_session.h"

#include <string>

namespace gs::cli {

struct RecordOptions {
    std::string folder;
    bool overwrite = false;
    double rest_s = 0.5;      // neutral pose, at rest, before t = 0
    bool manualSetup = false; // the operator sets the robot up (robots without SET_SETUP)
    std::string robotId = "ragno-v1";
    std::string description; // dataset.json description when the file is new
};

struct RecordOutcome {
    std::string id;
    size_t rows = 0;
    bool complete = false;
    std::string message; // why it is incomplete
    std::string csvPath;
};

/// Throws std::runtime_error if the experiment cannot start (robot refuses the setup, the CSV
/// exists without `overwrite`); once rows are being written, failures end in an incomplete
/// outcome instead.
RecordOutcome recordExperiment(RobotSession& session, const PlannedExperiment& plan,
                               const RecordOptions& options);

} // namespace gs::cli
