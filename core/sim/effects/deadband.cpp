// Dead band: the servo ignores angle errors smaller than half the band (eq. 1's commanded
// speed is zero there).
#include "sim/effects/deadband.h"
#include "common/units.h"

#include <cmath>

namespace gs::sim {

namespace {

class DeadbandRuntime : public EffectRuntime {
public:
    explicit DeadbandRuntime(double halfBand_rad) : halfBand_(halfBand_rad) {}
    unsigned hooks() const override { return OnServo; }
    double servoSpeed(double err, double omega) const override {
        return std::abs(err) < halfBand_ ? 0.0 : omega;
    }

private:
    double halfBand_;
};

class Deadband : public Effect {
public:
    Deadband()
        : Effect({"deadband",
                  "the servo ignores angle errors smaller than half the band",
                  "steady-state offsets after small steps; settling that stops short of the "
                  "reference",
                  {{"width_deg", "deg", "servo dead band: no correction below half of it", 0.1,
                    10.0, 1.0, 1.5, 4.0}},
                  JointSelector::None,
                  -1,
                  true,
                  {}}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double) const override {
        return std::make_unique<DeadbandRuntime>(0.5 * s.values[0] * kRadPerDeg);
    }
    StartGrid startGrid(bool) const override { return {{0.5}, {2.0}, {5.0}}; }
};

} // namespace

const Effect& deadbandEffect() {
    static const Deadband effect;
    return effect;
}

} // namespace gs::sim
