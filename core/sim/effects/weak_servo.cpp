// Weak servo: one servo delivers less torque than the rest (its torque limit is lower).
#include "sim/effects/weak_servo.h"

namespace gs::sim {

namespace {

class WeakServo : public Effect {
public:
    WeakServo()
        : Effect(
              {"weak_servo",
               "one servo delivers less torque than the rest",
               "that joint lags under load: its leg in gaits and the trunk lift",
               {{"torque_nm", "N m", "torque limit of the weak servo", 0.05, 0.9, 0.45, 0.2, 0.45}},
               JointSelector::One,
               4, // leg 2 femur
               true,
               {Setups::Both,
                Channels::AllByDefault,
                false,
                JointPick::LargestLoadedResidual,
                {},
                Evidence::Saturation,
                FitSearch::Compass}}) {}

    double torqueLimit_nm(const EffectSettings& s, int joint, double limit) const override {
        return joint == s.joint ? s.values[0] : limit;
    }
    StartGrid startGrid(bool) const override { return {{0.25}}; }
};

} // namespace

const Effect& weakServoEffect() {
    static const WeakServo effect;
    return effect;
}

} // namespace gs::sim
