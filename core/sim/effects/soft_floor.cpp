// Soft floor: the floor (or the foot pad) yields like a spring-damper under each foot; ODE's
// soft contact (ERP/CFM from stiffness and damping) makes it implicit and stable.
#include "sim/effects/soft_floor.h"

namespace gs::sim {

namespace {

class SoftFloorRuntime : public EffectRuntime {
public:
    SoftFloorRuntime(double kp, double kd, double h) : kp_(kp), kd_(kd), h_(h) {}
    unsigned hooks() const override { return OnContact; }
    void contact(dContact& c, bool foot) const override {
        if (!foot)
            return;
        c.surface.mode |= dContactSoftERP | dContactSoftCFM;
        c.surface.soft_erp = h_ * kp_ / (h_ * kp_ + kd_);
        c.surface.soft_cfm = 1.0 / (h_ * kp_ + kd_);
    }

private:
    double kp_, kd_, h_;
};

class SoftFloor : public Effect {
public:
    SoftFloor()
        : Effect({"soft_floor",
                  "the floor (or foot pad) yields like a spring-damper",
                  "trunk height and bounce on the floor only; invisible on the stand",
                  {{"stiffness_n_per_m", "N/m", "floor contact stiffness per foot", 200.0, 50000.0,
                    5000.0, 800.0, 3000.0},
                   {"damping_ns_per_m", "N s/m", "floor contact damping per foot", 1.0, 500.0, 50.0,
                    20.0, 80.0}},
                  JointSelector::None,
                  -1,
                  true,
                  floorOnlyHints()}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double h) const override {
        return std::make_unique<SoftFloorRuntime>(s.values[0], s.values[1], h);
    }
    StartGrid startGrid(bool) const override { return {{1500.0}}; }
};

} // namespace

const Effect& softFloorEffect() {
    static const SoftFloor effect;
    return effect;
}

} // namespace gs::sim
