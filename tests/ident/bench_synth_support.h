#pragma once
// Synthesized pendulum-bench data for the bench diagnosis tests: logs shaped like the real
// STS3215 series (docs/bench-setup.md; the five trajectories, several kp, the two bench
// set-ups), goals drawn from a seed, the angle simulated by a known model and read like the
// servo's encoder: Gaussian noise, then quantised to its 4096 steps per turn.
#include "common/rng.h"
#include "common/units.h"
#include "ident/bench_compare.h"
#include "ident/bench_log.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace gs::ident::test {

struct BenchSetup {
    double mass_kg, length_m;
};

struct BenchSynthSpec {
    std::vector<BenchSetup> setups = {{0.535, 0.10}, {1.1682, 0.15}};
    std::vector<std::string> trajectories = {"brutal", "sin_sin", "sin_time_square", "up_and_down",
                                             "lift_and_drop"};
    std::vector<double> kps = {8, 12, 24}; // kp 12 is held out (ident/bench_identify.h)
    double duration_s = 2.0;
    double dt_s = 0.005;       // the logs' 200 Hz
    double noise_rad = 0.0005; // before quantisation
    bool quantised = true;     // to 2 pi / 4096 rad
};

/// Smooth 0 -> 1 over [0, 1].
inline double smoothstep(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
}

/// The goal [rad] at time t of one trajectory (its shape drawn once per log from `rng`), and
/// whether the torque is on.
struct GoalShape {
    std::string kind;
    double a = 0, b = 0, c = 0, d = 0, T = 2;
    std::vector<double> levels;

    GoalShape(const std::string& k, double duration, Rng& rng) : kind(k), T(duration) {
        a = rng.uniform(0.8, 1.2);
        b = rng.uniform(0.3, 0.8);
        c = rng.uniform(0.1, 0.3);
        d = rng.uniform(1.5, 3.0);
        for (int i = 0; i < 8; ++i)
            levels.push_back(rng.uniform(-1.2, 1.2));
    }
    double goal(double t) const {
        const double pi = std::numbers::pi;
        if (kind == "brutal") // steps every 0.4 s
            return t < 0.2 ? 0.0 : levels[static_cast<size_t>((t - 0.2) / 0.4) % levels.size()];
        if (kind == "sin_sin")
            return 0.7 * a * std::sin(2 * pi * b * t) + c * std::sin(2 * pi * d * t);
        if (kind == "sin_time_square")
            return a * std::sin((0.6 + b) * t * t);
        if (kind == "up_and_down") // lift, lower slightly and hold, return
            return (a + 0.2) * smoothstep(t / (0.35 * T)) - 0.2 * smoothstep((t - 0.4 * T) / 0.1) -
                   a * smoothstep((t - 0.7 * T) / (0.25 * T));
        return a * smoothstep(t / (0.3 * T)); // lift_and_drop: lift, hold, torque off
    }
    bool torqueOn(double t) const { return kind != "lift_and_drop" || t < 0.55 * T; }
};

/// One experiment per set-up x trajectory x kp, the angle measured from `truth`.
inline Dataset synthesizeBench(const sim::BenchModel& truth, const BenchSynthSpec& spec,
                               uint64_t seed) {
    Rng rng(seed);
    Dataset d;
    d.folder = "synthetic-bench-" + std::to_string(seed);
    const double step_rad = 2 * std::numbers::pi / 4096;
    int n = 0;
    for (const BenchSetup& setup : spec.setups)
        for (const std::string& kind : spec.trajectories)
            for (double kp : spec.kps) {
                const GoalShape shape(kind, spec.duration_s, rng);
                BenchLog log;
                log.file = kind + ".json";
                log.mass_kg = setup.mass_kg;
                log.length_m = setup.length_m;
                log.kp = kp;
                log.vin_v = 12;
                log.trajectory = kind;
                const int samples = static_cast<int>(std::lround(spec.duration_s / spec.dt_s));
                for (int i = 0; i < samples; ++i) {
                    const double t = spec.dt_s * i;
                    log.entries.push_back({t, 0.0, shape.goal(t), shape.torqueOn(t), 0, 0, 12, 37});
                }
                Experiment e = benchExperiment(log, "s" + std::to_string(n++) + "_" + kind);
                std::vector<double> q = replayBench(truth, e).simulated_deg;
                for (double& v : q) {
                    double rad = v * kRadPerDeg + spec.noise_rad * rng.normal();
                    if (spec.quantised)
                        rad = step_rad * std::round(rad / step_rad);
                    v = rad / kRadPerDeg;
                }
                e.table.measured[angleColumnName(0)] = q;
                d.experiments.push_back(std::move(e));
            }
    return d;
}

} // namespace gs::ident::test
