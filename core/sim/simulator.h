#pragma once
// The ODE model of the robot: trunk and 18 links as boxes, hinge joints driven by the servo of
// paper eq. 1, point feet on a rigid floor (or the trunk clamped on a stand), plus the model's
// effects. One Simulator per thread; many can run against one SimModel.
#include "sim/model.h"
#include "sim/sensors.h"

#include <memory>
#include <string>
#include <vector>

namespace gs::sim {

/// A box of the robot for drawing: size and pose in the world.
struct BodyBox {
    Eigen::Vector3d size_m;
    Eigen::Vector3d position_m;
    Eigen::Quaterniond orientation;
    int leg = -1;       // -1 trunk, 0..5 legs
    int part = 0;       // 0 trunk / coxa, 1 femur, 2 tibia, 3 a body an effect adds (payload)
    double mass_kg = 0; // part 3 only: its mass
};

/// Which legs to build. On the stand the legs do not interact (the trunk is clamped), so an
/// experiment that moves one leg need only simulate that leg; on the floor all legs are built.
using LegMask = std::array<bool, robot::kLegs>;
constexpr LegMask kAllLegs{true, true, true, true, true, true};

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
    /// ODE's message when a fatal ODE error ended the simulation ("" otherwise); blewUp() is
    /// then true and step() does nothing (sim/ode_thread.h).
    const std::string& odeError() const;
    /// Self-collision between links of neighbouring legs (checked every 10 steps).
    bool selfCollision() const;

    /// Legs actually simulated (all on the floor); others report their neutral pose.
    const LegMask& legs() const;

    std::vector<BodyBox> boxes() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace gs::sim
