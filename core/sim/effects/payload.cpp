// Payload: an extra mass carried on the trunk at an offset: a small box fixed to the trunk
// (3 cm above its centre, offset right and forward by the parameters).
#include "sim/effects/payload.h"

namespace gs::sim {

namespace {

constexpr double kHeight_m = 0.03; // above the trunk centre (not identified)

class PayloadRuntime : public EffectRuntime {
public:
    explicit PayloadRuntime(const EffectSettings& s) : s_(s) {}
    unsigned hooks() const override { return OnBuild; }
    void build(BuildContext& b) override {
        const Eigen::Vector3d pos =
            b.origin + Eigen::Vector3d(s_.values[1], s_.values[2], kHeight_m);
        dBodyID payload = b.addBody(Eigen::Vector3d(0.03, 0.03, 0.02), s_.values[0], pos);
        dJointID fixed = dJointCreateFixed(b.world, nullptr);
        dJointAttach(fixed, payload, b.trunk);
        dJointSetFixed(fixed);
    }

private:
    EffectSettings s_;
};

class Payload : public Effect {
public:
    Payload()
        : Effect({"payload",
                  "an extra mass carried on the trunk at an offset",
                  "trunk height, tilt and gait distance on the floor; invisible on the stand",
                  {{"mass_kg", "kg", "extra mass carried on the trunk", 0.0, 1.0, 0.2, 0.25, 0.6},
                   {"x_m", "m", "payload offset to the right of the trunk centre", -0.06, 0.06, 0.0,
                    -0.03, 0.03},
                   {"y_m", "m", "payload offset forward of the trunk centre", -0.11, 0.11, 0.0,
                    -0.06, 0.06}},
                  JointSelector::None,
                  -1,
                  true,
                  // fitted with the trunk's own mass: the base's has absorbed the payload
                  floorOnlyHints({"trunk_mass"})}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double) const override {
        if (!(s.values[0] > 0))
            return nullptr;
        return std::make_unique<PayloadRuntime>(s);
    }
    StartGrid startGrid(bool allChannels) const override {
        if (!allChannels)
            return {{0.4}};
        // mass, x, y and the trunk's own mass: the attitude and IMU channels see the offset
        // from either side; the base's trunk mass has absorbed the payload and more (it also
        // stands in for the offset), so the trunk mass starts afresh too
        StartGrid g;
        for (double trunk : {1.0, 1.2})
            for (double mass : {0.2, 0.4})
                for (double y : {-0.04, 0.0, 0.04})
                    g.push_back({mass, 0.0, y, trunk});
        return g;
    }
};

} // namespace

const Effect& payloadEffect() {
    static const Payload effect;
    return effect;
}

} // namespace gs::sim
