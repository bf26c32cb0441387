// Sensor offset: one joint's angle sensor reads with a constant offset (the motion is the
// same; only the measured angle differs).
#include "sim/effects/sensor_offset.h"

namespace gs::sim {

namespace {

class SensorOffsetRuntime : public EffectRuntime {
public:
    SensorOffsetRuntime(int joint, double offset_deg) : joint_(joint), offset_(offset_deg) {}
    unsigned hooks() const override { return OnSensors; }
    void sense(SensorFrame& s) const override { s.qMeasured_deg[joint_] += offset_; }

private:
    int joint_;
    double offset_;
};

class SensorOffset : public Effect {
public:
    SensorOffset()
        : Effect({"sensor_offset",
                  "one joint's angle sensor reads with a constant offset",
                  "a constant offset in that joint's measured angle in every experiment",
                  {{"offset_deg", "deg", "offset of one joint's angle sensor", -10.0, 10.0, 2.0,
                    2.0, 5.0}},
                  JointSelector::One,
                  4,
                  true,
                  {Setups::Stand,
                   Channels::All,
                   true,
                   JointPick::LargestMeanResidual,
                   {},
                   Evidence::OwnAngle}}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double) const override {
        return std::make_unique<SensorOffsetRuntime>(s.joint, s.values[0]);
    }
    StartGrid startGrid(bool) const override { return {{-3.0}, {3.0}}; }
};

} // namespace

const Effect& sensorOffsetEffect() {
    static const SensorOffset effect;
    return effect;
}

} // namespace gs::sim
