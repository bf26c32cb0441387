// Backlash: gear lost motion. The servo's own (motor-side) angle is a state of its own; the
// gear either drives the link at one face of the band (contact ±1) or lets it move freely
// inside it (0). The servo loop of eq. 1 acts on the motor-side angle. On the servo bench
// (sim/bench_simulator.h) the same band sits between the DC motor's side (its armature, its
// gearbox friction) and the pendulum; the encoder reads the pendulum.
#include "sim/effects/backlash.h"
#include "common/units.h"

#include <array>
#include <cmath>

namespace gs::sim {

namespace {

// The link engages the motor's gear face when it reaches the edge of the band; the engaged
// face is pulled back onto the edge with this Baumgarte factor per step.
constexpr double kEdgeGain = 0.2;
// An engaged face lets go when it would have to pull the link.
constexpr double kReleaseTorque_nm = 1e-4;

struct GearState {
    double motor_rad = 0;
    int contact = 0;
};

class BacklashRuntime : public EffectRuntime {
public:
    BacklashRuntime(const EffectSettings& s, double h)
        : halfBand_(0.5 * s.values[0] * kRadPerDeg), h_(h) {
        for (int j = 0; j < robot::kJoints; ++j)
            on_[j] = jointListed(s.joints, j);
    }
    unsigned hooks() const override { return OnDrive; }
    bool drives(int joint) const override { return on_[joint]; }
    double motorAngle(int joint, dJointID) const override { return gear_[joint].motor_rad; }

    void drive(int j, dJointID hinge, double omega, double torqueLimit_nm) override {
        GearState& g = gear_[j];
        omega_[j] = omega;
        const double q = dJointGetHingeAngle(hinge);
        const double gap = q - g.motor_rad;
        // engage a face only when the link presses into it (not when it has just let go)
        const double relative = dJointGetHingeAngleRate(hinge) - omega;
        if (g.contact == 0 && gap >= halfBand_ && relative >= 0)
            g.contact = 1;
        else if (g.contact == 0 && gap <= -halfBand_ && relative <= 0)
            g.contact = -1;
        if (g.contact != 0) {
            // engaged: the motor drives the link, held onto the face it touches
            const double edge = g.motor_rad + g.contact * halfBand_;
            dJointSetHingeParam(hinge, dParamVel, omega + kEdgeGain * (edge - q) / h_);
            dJointSetHingeParam(hinge, dParamFMax, torqueLimit_nm);
        } else {
            dJointSetHingeParam(hinge, dParamVel, 0.0);
            dJointSetHingeParam(hinge, dParamFMax, 0.0); // free inside the band
        }
    }

    /// A face that would have to pull the link lets go; the motor side moves with the link
    /// while engaged, at its commanded speed while free.
    void afterStep(int j, double q, double tau) override {
        GearState& g = gear_[j];
        if ((g.contact > 0 && tau > kReleaseTorque_nm) ||
            (g.contact < 0 && tau < -kReleaseTorque_nm))
            g.contact = 0;
        if (g.contact != 0)
            g.motor_rad = q - g.contact * halfBand_;
        else
            g.motor_rad += omega_[j] * h_;
    }
    void snapshot() override { settled_ = gear_; }
    void restore() override { gear_ = settled_; }

private:
    double halfBand_;
    double h_;
    std::array<bool, robot::kJoints> on_{};
    std::array<GearState, robot::kJoints> gear_{}, settled_{};
    std::array<double, robot::kJoints> omega_{}; // last commanded motor speed
};

/// The bench's form (sim/bench_simulator.h integrates the motor side): a face engages when
/// the load reaches the band's edge pressing into it.
class BenchGearRuntime : public EffectRuntime {
public:
    explicit BenchGearRuntime(const EffectSettings& s)
        : halfBand_(0.5 * s.values[0] * kRadPerDeg) {}
    unsigned hooks() const override { return OnGear; }
    double gearHalfBand_rad() const override { return halfBand_; }
    int gearEngages(double gap, double relative) const override {
        if (gap >= halfBand_ && relative >= 0)
            return 1;
        if (gap <= -halfBand_ && relative <= 0)
            return -1;
        return 0;
    }

private:
    double halfBand_;
};

class Backlash : public Effect {
public:
    Backlash()
        : Effect({"backlash",
                  "gear lost motion: the link moves freely inside a band around the motor angle",
                  "joint angles and foot positions just after each reversal of joint velocity; "
                  "stand steps",
                  {{"width_deg", "deg", "full width of the gear's lost-motion band", 0.1, 10.0, 2.0,
                    2.5, 6.0}},
                  JointSelector::List,
                  -1,
                  true,
                  {Setups::Stand,
                   Channels::Scored,
                   false,
                   JointPick::None,
                   {},
                   Evidence::Reversals}}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double h) const override {
        if (s.values[0] <= 0)
            return nullptr;
        return std::make_unique<BacklashRuntime>(s, h);
    }
    StartGrid startGrid(bool) const override { return {{1.0}, {3.0}, {6.0}}; }
    bool onBench() const override { return true; }
    std::unique_ptr<EffectRuntime> instantiateBench(const EffectSettings& s) const override {
        if (s.values[0] <= 0)
            return nullptr;
        return std::make_unique<BenchGearRuntime>(s);
    }
};

} // namespace

const Effect& backlashEffect() {
    static const Backlash effect;
    return effect;
}

} // namespace gs::sim
