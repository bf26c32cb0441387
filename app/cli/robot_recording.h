#pragma once
// Records one planned experiment from a robot into a data set folder (the studio and the CLI
// share link::ExperimentRecording; this runs it to the end in the CLI's event loop, asking
// the operator on the terminal with --manual-setup).
#include "link/recording/experiment_recording.h"
#include "robot_experiments.h"
#include "robot_session.h"

namespace gs::cli {

using link::RecordOptions;
using link::RecordOutcome;

/// Throws std::runtime_error if the experiment cannot start (robot refuses the setup, the CSV
/// exists without `overwrite`); once rows are being written, failures end in an incomplete
/// outcome instead.
RecordOutcome recordExperiment(RobotSession& session, const PlannedExperiment& plan,
                               const RecordOptions& options);

} // namespace gs::cli
