#pragma once
// The bench's baseline: the same robot and gait stepped by a plain ODE loop with no studio
// code around it (no Simulator, no sensors, no feasibility checks). Kept deliberately apart
// from core/ so that the ratio in `gaitstudio-cli bench` shows the studio's own overhead.
#include <array>
#include <vector>

namespace gs::cli {

struct ReferenceRobot {
    // geometry and the per-step references (degrees relative to neutral, 18 per control step)
    std::vector<std::array<double, 18>> refs_deg;
    double duration_s = 1.6;
};

/// Runs `evaluations` evaluations of the gait and returns the trunk's forward distance of the
/// last one (so the work cannot be optimised away).
double runReferenceLoop(const ReferenceRobot& robot, int evaluations);

} // namespace gs::cli
