// Joint friction: Coulomb (smoothed over 0.02 rad/s) and viscous friction torques in every
// joint, added before each step on top of the servo's.
#include "sim/effects/joint_friction.h"

#include <cmath>

namespace gs::sim {

namespace {

class JointFrictionRuntime : public EffectRuntime {
public:
    JointFrictionRuntime(double coulomb_nm, double viscous_nms)
        : coulomb_(coulomb_nm), viscous_(viscous_nms) {}
    unsigned hooks() const override { return OnTorque; }
    void addTorques(const std::array<dJointID, robot::kJoints>& hinges) const override {
        for (dJointID hinge : hinges) {
            if (!hinge)
                continue;
            const double w = dJointGetHingeAngleRate(hinge);
            const double tau = -(coulomb_ * std::tanh(w / 0.02) + viscous_ * w);
            dJointAddHingeTorque(hinge, tau);
        }
    }

    bool jointFriction(double& coulomb_nm, double& viscous_nms) const override {
        coulomb_nm = coulomb_;
        viscous_nms = viscous_;
        return true;
    }

private:
    double coulomb_, viscous_;
};

class JointFriction : public Effect {
public:
    JointFriction()
        : Effect({"joint_friction",
                  "Coulomb and viscous friction in the joints",
                  "only where the 0.9 N m motor saturates: loaded joints in gaits, fast steps",
                  {{"coulomb_nm", "N m", "Coulomb friction torque in each joint", 0.0, 0.5, 0.05,
                    0.1, 0.25},
                   {"viscous_nms", "N m s/rad", "viscous friction in each joint", 0.0, 0.2, 0.01,
                    0.0, 0.03}},
                  JointSelector::None,
                  -1,
                  true,
                  {Setups::Both,
                   Channels::AllByDefault,
                   false,
                   JointPick::None,
                   {},
                   Evidence::Saturation}}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double) const override {
        return std::make_unique<JointFrictionRuntime>(s.values[0], s.values[1]);
    }
    StartGrid startGrid(bool) const override { return {{0.2}}; }
};

} // namespace

const Effect& jointFrictionEffect() {
    static const JointFriction effect;
    return effect;
}

} // namespace gs::sim
