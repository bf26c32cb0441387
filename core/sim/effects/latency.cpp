// Latency: the servo acts on each reference a fixed time after it was sent (a transport
// delay of whole steps on the command).
#include "sim/effects/latency.h"

#include <cmath>
#include <deque>

namespace gs::sim {

namespace {

class LatencyRuntime : public EffectRuntime {
public:
    explicit LatencyRuntime(int steps) : steps_(steps) {}
    unsigned hooks() const override { return OnCommand; }
    // The queue holds the last `steps_` references; it starts full of the settling pose, so
    // nothing new arrives before the delay has passed.
    void reset(const robot::JointArray& refs) override {
        queue_.assign(static_cast<size_t>(steps_), refs);
    }
    const robot::JointArray& command(const robot::JointArray& refs) override {
        queue_.push_back(refs);
        while (static_cast<int>(queue_.size()) > steps_ + 1)
            queue_.pop_front();
        return queue_.front();
    }

private:
    int steps_;
    std::deque<robot::JointArray> queue_;
};

class Latency : public Effect {
public:
    Latency()
        : Effect({"latency",
                  "the servo acts on each reference a fixed time after it was sent",
                  "every response starts late by the same time: stand steps and gaits alike",
                  {{"delay_ms", "ms", "delay between sending a reference and the servo using it",
                    1.0, 150.0, 20.0, 25.0, 80.0}},
                  JointSelector::None,
                  -1,
                  true,
                  {}}) {}

    std::unique_ptr<EffectRuntime> instantiate(const EffectSettings& s, double h) const override {
        const int steps = static_cast<int>(std::lround(s.values[0] * 1e-3 / h));
        if (steps <= 0)
            return nullptr;
        return std::make_unique<LatencyRuntime>(steps);
    }
    StartGrid startGrid(bool) const override { return {{10.0}, {40.0}, {90.0}}; }
};

} // namespace

const Effect& latencyEffect() {
    static const Latency effect;
    return effect;
}

} // namespace gs::sim
