// Gear compliance: a series spring-damper between the servo's motor and its link. The motor
// side is a velocity source following eq. 1 on its own angle θm (integrated here, one state per
// joint); the link is driven through a torsional spring of stiffness K and damping D:
//     τ = K (θm − q) + D (θ̇m − q̇),  |τ| ≤ the servo's torque limit.
// The torque is applied implicitly through the hinge's angular motor: a motor row with target
// speed v and constraint-force mixing c delivers τ = (v − q̇') / c, q̇' the speed after the step
// (ODE's soft constraint). With c = 1 / (D + hK) and v = (K (θm' − q) + D θ̇m) / (D + hK) that
// is exactly K (θm' − q − h q̇') + D (θ̇m − q̇'): the spring-damper of backward Euler at
// q' = q + h q̇', stable at the 1 ms step for any K and D (an explicit spring torque is not
// for a stiff gear on a light tibia). The motor row's force bound is the torque limit: a motor
// that cannot wind the spring further is back-driven (θm is held at q ± limit / K).
#include "sim/effects/gear_compliance.h"

#include <algorithm>
#include <array>

namespace gs::sim {

namespace {

class GearComplianceRuntime : public EffectRuntime {
public:
    GearComplianceRuntime(const EffectSettings& s, double h)
        : k_(s.values[0]), d_(s.values[1]), h_(h) {
        for (int j = 0; j < robot::kJoints; ++j)
            on_[j] = jointListed(s.joints, j);
    }
    unsigned hooks() const override { return OnDrive; }
    bool drives(int joint) const override { return on_[joint]; }
    double motorAngle(int joint, dJointID) const override { return motor_[joint]; }

    void drive(int j, dJointID hinge, double omega, double torqueLimit_nm) override {
        omega_[j] = omega;
        limit_[j] = torqueLimit_nm;
        const double q = dJointGetHingeAngle(hinge);
        const double next = motor_[j] + h_ * omega; // the motor side after this step
        const double stiff = d_ + h_ * k_;
        dJointSetHingeParam(hinge, dParamVel, (k_ * (next - q) + d_ * omega) / stiff);
        dJointSetHingeParam(hinge, dParamCFM, 1.0 / stiff);
        dJointSetHingeParam(hinge, dParamFMax, torqueLimit_nm);
    }
    void afterStep(int j, double q, double) override {
        const double wound = limit_[j] / k_;
        motor_[j] = std::clamp(motor_[j] + h_ * omega_[j], q - wound, q + wound);
    }
    void snapshot() override { settled_ = motor_; }
    void restore() override { motor_ = settled_; }

private:
    double k_, d_, h_;
    std::array<bool, robot::kJoints> on_{};
    std::array<double, robot::kJoints> motor_{}, settled_{}, omega_{}, limit_{};
};

class GearCompliance : public Effect {
public:
    GearCompliance()
        : Effect({"gear_compliance",
                  "the gear is a torsional spring-damper between the motor and the link",
                  "joint angles that sag under load and ring after fast steps: stand steps with "
                  "the leg's weight on the femur and tibia, gaits",
                  {{"stiffness_nm_per_rad", "N m/rad", "torsional stiffness of each joint's gear",
                    1.0, 1000.0, 20.0, 4.0, 12.0},
                   {"damping_nms_per_rad", "N m s/rad", "damping of each joint's gear", 0.0, 1.0,
                    0.02, 0.005, 0.03}},
                  JointSelector::List,
                  -1,
                  false,
                  {Setups::Stand,
                   Channels::AllByDefault,
                   false,
                   JointPick::None,
                   {},
                   Evidence::Activity}}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double h) const override {
        if (!(s.values[0] > 0))
            return nullptr;
        return std::make_unique<GearComplianceRuntime>(s, h);
    }
    StartGrid startGrid(bool) const override { return {{3.0}, {10.0}, {40.0}}; }
};

} // namespace

const Effect& gearComplianceEffect() {
    static const GearCompliance effect;
    return effect;
}

} // namespace gs::sim
