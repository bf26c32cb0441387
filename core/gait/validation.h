#pragma once
// Checks a gait value; every failure is a gs::InputError naming the source, the key of the gait
// file ("legs[2][5]", "references_deg[3][7]", "rules.cycle_length") and the offending value.
#include "gait/gait.h"

#include <array>
#include <string>

namespace gs::gait {

using JointRanges = std::array<robot::JointRange, robot::kJointsPerLeg>;

/// The joint ranges of the reference robot (core/robot defaults: coxa/femur ±60, tibia −40..120).
JointRanges defaultJointRanges();

/// Shape (steps, rows), leg states 0..5, cycle length 2..steps, finite references inside
/// `ranges`, and the rules: every derived cell of an active column equals what its rule gives.
void validateGait(const Gait& gait, const std::string& source,
                  const JointRanges& ranges = defaultJointRanges());

/// "leg 3 femur" for joint index 7.
std::string jointLabel(int joint);

} // namespace gs::gait
