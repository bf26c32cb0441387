#pragma once
// The simulated robot: trunk and 18 links as boxes, hinge joints driven by the servo of
// paper eq. 1, point feet on a rigid floor (or the trunk clamped on a stand), plus the model's
// effects, in the physics engine the model names (SimModel::engine; sim/engine.h). One
// Simulator per thread; many can run against one SimModel.
#include "sim/engine.h"
#include "sim/model.h"
#include "sim/sensors.h"

#include <memory>
#include <string>
#include <vector>

namespace gs::sim {

class Simulator {
public:
    /// Builds the world and lets the robot settle for `settle_s` in the neutral pose (the
    /// data sets' robot rested 0.5 s before t = 0). Throws InputError for an unusable model.
    Simulator(const SimModel& model, Setup setup, double settle_s = 0.5,
              const LegMask& legs = kAllLegs);
    ~Simulator();
    Simulator(const Simulator&) = delete;
    Simulator& operator=(const Simulator&) = delete;

    /// Back to the settled state at t = 0 (bit-identical to a freshly built simulator).
    void reset();
    /// References in degrees relative to neutral, held until the next call.
    void setReferences(const robot::JointArray& refs_deg);
    /// One integration step of model().step_s().
    void step();

    double time_s() const;
    double step_s() const;
    const SensorFrame& sensors() const;
    const SimModel& model() const;
    Setup setup() const;
    /// True once the state became non-finite or absurd; the run should stop and be judged unfit.
    bool blewUp() const;
    /// The engine's message when a fatal error ended the simulation ("" otherwise): ODE's
    /// fatal errors (sim/ode_thread.h), MuJoCo's; blewUp() is then true and step() does
    /// nothing.
    const std::string& odeError() const;
    /// Self-collision between links of neighbouring legs (checked every 10 steps).
    bool selfCollision() const;

    /// Legs actually simulated (all on the floor); others report their neutral pose.
    const LegMask& legs() const;

    std::vector<BodyBox> boxes() const;

    /// The engine that runs (the model's).
    Engine engine() const;

private:
    struct Impl; // the ODE engine's world (simulator_impl.h), kept under its first name
    friend class OdeEngine;
    std::unique_ptr<PhysicsEngine> engine_;
};

} // namespace gs::sim
