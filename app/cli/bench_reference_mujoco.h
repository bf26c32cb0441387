#pragma once
// The bench's MuJoCo baseline: the MJCF model the MuJoCo engine compiles (the same robot),
// stepped by a plain mj_step loop with the servo of eq. 1 and nothing of the studio around it
// (no Simulator, no sensors, no feasibility checks, no effects), as bench_reference.h is for
// ODE. Built when the MuJoCo engine is (GS_HAVE_MUJOCO).
#include "bench_reference.h"
#include "sim/model.h"

namespace gs::cli {

/// Runs `evaluations` evaluations of the gait from the model's initial state and returns the
/// trunk's forward distance of the last one.
double runMujocoReferenceLoop(const sim::SimModel& model, const ReferenceRobot& robot,
                              int evaluations);

} // namespace gs::cli
