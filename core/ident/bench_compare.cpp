#include "ident/bench_compare.h"
#include "common/units.h"

#include "common/error.h"
#include "common/parallel.h"
#include "sim/bench_simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace gs::ident {

namespace {

const std::vector<double>* optionalColumn(const Experiment& e, const char* name) {
    return e.table.has(name) ? &e.table.column(name) : nullptr;
}

/// The commands as the servo sees them `delay` after they were recorded: the goal linearly
/// interpolated in time, torque enable as last recorded; before the first row, the first.
struct DelayedCommands {
    const Experiment& e;
    const std::vector<double>* enable;
    double delay_s;
    size_t k = 0; // last row with t <= the delayed time (advances monotonically)

    void at(double t, double& goal_rad, bool& on) {
        const auto& ts = e.table.t_s;
        const double td = t - delay_s;
        while (k + 1 < ts.size() && ts[k + 1] <= td)
            ++k;
        const double g0 = e.table.refs_deg[k][0];
        if (td <= ts[k] || k + 1 >= ts.size()) {
            goal_rad = g0 * kRadPerDeg;
        } else {
            const double f = (td - ts[k]) / (ts[k + 1] - ts[k]);
            goal_rad = (g0 + f * (e.table.refs_deg[k + 1][0] - g0)) * kRadPerDeg;
        }
        on = !enable || std::isnan((*enable)[k]) || (*enable)[k] >= 0.5;
    }
};

} // namespace

bool isBenchDataset(const Dataset& data) {
    if (data.experiments.empty())
        return false;
    for (const auto& e : data.experiments)
        if (e.setup != Setup::Bench)
            return false;
    return true;
}

BenchReplay replayBench(const sim::BenchModel& model, const Experiment& e) {
    if (e.setup != Setup::Bench || !e.bench)
        throwInputError(e.path, "setup",
                        "experiment " + e.id + " is not a bench experiment with its conditions",
                        setupName(e.setup));
    const std::string q = angleColumnName(0);
    if (!e.table.has(q))
        throwInputError(e.path, q, "a bench experiment needs the measured pendulum angle");
    BenchReplay out;
    out.id = e.id;
    const size_t n = e.table.rows();
    if (n == 0)
        return out;
    const std::vector<double>& measured = e.table.column(q);
    const auto* enable = optionalColumn(e, kBenchTorqueEnable);
    const auto* volts = optionalColumn(e, kBenchVolts);
    const auto* speed = optionalColumn(e, kBenchSpeed);
    if (model.supply == sim::BenchSupply::Measured && !volts)
        throwInputError(e.path, kBenchVolts,
                        "the model uses the measured supply, the experiment has no such column");

    sim::BenchSimulator sim(model, e.bench->mass_kg, e.bench->length_m);
    double q0 = 0;
    for (double v : measured)
        if (!std::isnan(v)) {
            q0 = v * kRadPerDeg;
            break;
        }
    const double w0 = speed && !std::isnan((*speed)[0]) ? (*speed)[0] * kRadPerDeg : 0.0;
    sim.reset(q0, w0);
    double supply = e.bench->vin_v;
    DelayedCommands commands{e, enable, model.commandDelay_s};
    double internalGoal = q0; // the firmware's rate-limited goal (goal_rate_limit_rad_s)
    bool haveGoal = false;
    out.t_s = e.table.t_s;
    out.simulated_deg.reserve(n);
    out.motorTorque_nm.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        out.simulated_deg.push_back(sim.angle_rad() / kRadPerDeg);
        if (i + 1 == n)
            break;
        sim::BenchStepInput in;
        commands.at(e.table.t_s[i], in.goal_rad, in.torqueEnabled);
        const double dt = e.table.t_s[i + 1] - e.table.t_s[i];
        if (model.goalRateLimit_rad_s > 0) {
            if (!haveGoal)
                internalGoal = in.goal_rad;
            haveGoal = true;
            const double maxStep = model.goalRateLimit_rad_s * dt;
            internalGoal = std::clamp(in.goal_rad, internalGoal - maxStep, internalGoal + maxStep);
            in.goal_rad = internalGoal;
        }
        in.kp = e.bench->kp;
        if (model.supply == sim::BenchSupply::Measured && !std::isnan((*volts)[i]))
            supply = (*volts)[i];
        in.supply_v = supply;
        sim.step(in, dt);
        out.motorTorque_nm.push_back(sim.lastMotorTorque_nm());
        if (sim.blewUp()) {
            out.blewUp = true;
            break;
        }
    }
    out.motorTorque_nm.resize(out.simulated_deg.size(), 0.0);
    return out;
}

BenchComparison compareBench(const sim::BenchModel& model, const Dataset& data, int threads) {
    const auto t0 = std::chrono::steady_clock::now();
    BenchComparison r;
    r.model = model.name;
    r.friction = sim::bamFrictionName(model);
    r.effects = sim::benchEffectList(model);
    for (size_t i = 0; i < data.experiments.size(); ++i)
        if (data.experiments[i].setup != Setup::Bench)
            throwInputError(data.folder, "experiments[" + std::to_string(i) + "].setup",
                            "a bench comparison needs bench experiments only",
                            setupName(data.experiments[i].setup));
    r.replays.resize(data.experiments.size());
    r.experiments.resize(data.experiments.size());
    parallelFor(data.experiments.size(), threads > 0 ? threads : defaultThreadCount(),
                [&](size_t i, int) {
                    const Experiment& e = data.experiments[i];
                    r.replays[i] = replayBench(model, e);
                    BenchExperimentError& x = r.experiments[i];
                    x.id = e.id;
                    x.trajectory = e.bench->trajectory;
                    x.kp = e.bench->kp;
                    x.mass_kg = e.bench->mass_kg;
                    x.length_m = e.bench->length_m;
                    x.blewUp = r.replays[i].blewUp;
                    const std::vector<double>& m = e.table.column(angleColumnName(0));
                    double sum = 0;
                    for (size_t k = 0; k < m.size(); ++k) {
                        if (std::isnan(m[k]))
                            continue;
                        // rows after a blow-up count with the last simulated angle
                        const double s = k < r.replays[i].simulated_deg.size()
                                             ? r.replays[i].simulated_deg[k]
                                             : r.replays[i].simulated_deg.back();
                        const double err = std::abs(s - m[k]) * kRadPerDeg;
                        sum += err;
                        x.angleMax_rad = std::max(x.angleMax_rad, err);
                        ++x.samples;
                    }
                    x.angleMae_rad = x.samples ? sum / static_cast<double>(x.samples) : 0.0;
                });
    double sum = 0, sumExp = 0;
    for (const auto& x : r.experiments) {
        sum += x.angleMae_rad * static_cast<double>(x.samples);
        r.samples += x.samples;
        sumExp += x.angleMae_rad;
    }
    r.angleMae_rad = r.samples ? sum / static_cast<double>(r.samples) : 0.0;
    r.angleMaeOfExperiments_rad =
        r.experiments.empty() ? 0.0 : sumExp / static_cast<double>(r.experiments.size());
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

} // namespace gs::ident
