#pragma once
// The cross-engine check: a gait found on one physics engine walked again on the other. A
// speed that differs by more than the tolerance (15 %) flags the gait as living on an engine
// artefact rather than on the robot's physics.
#include "gait/gait.h"
#include "sim/model.h"

#include <string>

namespace gs::evaluation {

constexpr double kCrossEngineTolerance = 0.15;

/// The engine a gait found on `engine` is checked on.
constexpr sim::Engine otherEngine(sim::Engine engine) {
    return engine == sim::Engine::Ode ? sim::Engine::Mujoco : sim::Engine::Ode;
}

struct CrossEngineCheck {
    bool done = false;     // false: the other engine is not built or cannot run the model
    sim::Engine engine{};  // the other engine
    double speed_mps = 0;  // the gait's speed there
    double difference = 0; // relative to the own engine's speed: other / own - 1
    bool flagged = false;  // |difference| > tolerance
    std::string note;      // why not done, or what the flag means

    bool operator==(const CrossEngineCheck&) const = default;
};

/// Walks `gait` for `duration_s` on the engine that `model` does not name; `ownSpeed_mps` is
/// its speed on the model's own engine.
CrossEngineCheck crossEngineCheck(const sim::SimModel& model, const gait::Gait& gait,
                                  double duration_s, double ownSpeed_mps,
                                  double tolerance = kCrossEngineTolerance);

} // namespace gs::evaluation
