#pragma once
// The safety check on the command line: `gaitstudio-cli check-gait`, and the gate that
// `robot upload|play` pass before a gait goes to the robot (refused with exit 2 unless
// --override-safety).
#include "safety/safety_report.h"
#include "sim/model.h"

#include <string>

namespace gs::cli {

/// Loads the gait and the model ("" = default) and checks the gait. Throws InputError for
/// unreadable or invalid files.
safety::SafetyReport checkGaitFile(const std::string& gaitPath, const std::string& modelPath);

/// Checks the gait; a failing gait throws InputError listing the reasons unless `override`,
/// which prints them on stderr as a warning instead (also with --json: stdout stays JSON).
void requireSafeGait(const std::string& gaitPath, const std::string& modelPath, bool override);

} // namespace gs::cli
