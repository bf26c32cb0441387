// Foot friction: the feet slip; the foot-floor friction coefficient replaces the robot's.
#include "sim/effects/foot_friction.h"

namespace gs::sim {

namespace {

class FootFrictionRuntime : public EffectRuntime {
public:
    explicit FootFrictionRuntime(double mu) : mu_(mu) {}
    unsigned hooks() const override { return OnContact; }
    void contact(dContact& c, bool) const override { c.surface.mu = mu_; }

private:
    double mu_;
};

class FootFriction : public Effect {
public:
    FootFriction()
        : Effect({"foot_friction",
                  "the feet slip: floor friction lower than assumed",
                  "distance covered by gaits, yaw drift; invisible on the stand",
                  {{"mu", "", "foot-floor friction coefficient", 0.1, 3.0, 0.6, 0.25, 0.5}},
                  JointSelector::None,
                  -1,
                  true,
                  // fitted with the trunk's own mass, which stands in for the slip of the
                  // feet (a heavier trunk is slower too)
                  floorOnlyHints({"trunk_mass"})}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double) const override {
        return std::make_unique<FootFrictionRuntime>(s.values[0]);
    }
    StartGrid startGrid(bool allChannels) const override {
        if (!allChannels)
            return {{0.3}, {0.8}, {1.5}};
        StartGrid g; // mu and the trunk's own mass (see payload)
        for (double trunk : {1.0, 1.2})
            for (double mu : {0.3, 0.45, 0.7, 1.2})
                g.push_back({mu, trunk});
        return g;
    }
};

} // namespace

const Effect& footFrictionEffect() {
    static const FootFriction effect;
    return effect;
}

} // namespace gs::sim
