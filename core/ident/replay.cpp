#include "ident/replay.h"
#include "common/error.h"
#include "common/parallel.h"
#include "common/units.h"
#include "sim/ode_thread.h"
#include "sim/recorder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <numeric>

namespace gs::ident {

namespace {} // namespace

int legOfChannel(const std::string& name) {
    // q<L>_<J> and foot<L>_<axis>
    if (name.size() >= 2 && name[0] == 'q' && std::isdigit(static_cast<unsigned char>(name[1])))
        return name[1] - '1';
    if (name.rfind("foot", 0) == 0 && name.size() > 4)
        return name[4] - '1';
    return -1;
}

sim::LegMask legsNeeded(const Experiment& e) {
    sim::LegMask mask{};
    const auto& refs = e.table.refs_deg;
    for (int leg = 0; leg < robot::kLegs; ++leg)
        for (int j = 0; j < robot::kJointsPerLeg && !mask[leg]; ++j) {
            const int idx = robot::jointIndex(leg, j);
            for (size_t i = 1; i < refs.size(); ++i)
                if (refs[i][idx] != refs[0][idx]) {
                    mask[leg] = true;
                    break;
                }
            if (!refs.empty() && refs[0][idx] != 0.0)
                mask[leg] = true;
        }
    for (const auto& ch : e.channels) {
        const int leg = legOfChannel(ch);
        if (leg >= 0 && leg < robot::kLegs)
            mask[leg] = true;
    }
    return mask;
}

void appendChannels(const sim::TraceSample& s, sim::Setup setup, const sim::LegMask& legs,
                    std::map<std::string, std::vector<double>>& out) {
    static const char* axes[3] = {"_x", "_y", "_z"};
    for (int leg = 0; leg < robot::kLegs; ++leg) {
        if (!legs[leg])
            continue;
        const std::string L = std::to_string(leg + 1);
        for (int j = 0; j < robot::kJointsPerLeg; ++j)
            out[angleColumnName(robot::jointIndex(leg, j))].push_back(
                s.q_deg[robot::jointIndex(leg, j)]);
        for (int a = 0; a < 3; ++a)
            out["foot" + L + axes[a]].push_back(s.foot_trunk_m[leg][a]);
    }
    if (setup == sim::Setup::Floor) {
        out["trunk_x"].push_back(s.trunk_m.x());
        out["trunk_y"].push_back(s.trunk_m.y());
        out["trunk_z"].push_back(s.trunk_m.z());
        out["trunk_roll"].push_back(s.roll_deg);
        out["trunk_pitch"].push_back(s.pitch_deg);
        out["trunk_yaw"].push_back(s.yaw_deg);
        out["acc_x"].push_back(s.accX);
        out["acc_y"].push_back(s.accY);
        out["gyro_x"].push_back(s.gyro_deg_s.x());
        out["gyro_y"].push_back(s.gyro_deg_s.y());
        out["gyro_z"].push_back(s.gyro_deg_s.z());
    }
}

ReplaySession::ReplaySession(const sim::SimModel& model, ReplayOptions options)
    : model_(model), options_(options) {}

ReplaySession::~ReplaySession() = default;

namespace {

/// Steps `sim` through the experiment's rows, sampling at each row's time.
void runRows(sim::Simulator& sim, const Experiment& e, const sim::LegMask& legs,
             ExperimentReplay& out, bool firstPass) {
    const auto& table = e.table;
    const size_t n = table.rows();
    const double h = sim.step_s();
    sim::TraceRecorder recorder(sim);
    // Row i is sampled at t_s[i]; its references are sent from t_s[i] on.
    size_t refRow = 0;
    sim.setReferences(table.refs_deg[0]);
    long step = 0;
    for (size_t i = 0; i < n; ++i) {
        const long target = std::lround(table.t_s[i] / h);
        while (step < target && !sim.blewUp()) {
            const double t = step * h;
            while (refRow + 1 < n && table.t_s[refRow + 1] <= t + 0.5 * h)
                ++refRow;
            sim.setReferences(table.refs_deg[refRow]);
            sim.step();
            recorder.afterStep();
            ++step;
        }
        if (sim.blewUp()) {
            out.blewUp = true;
            out.warnings.push_back(
                e.id + ": the simulation became unstable at t = " + std::to_string(table.t_s[i]) +
                " s" + (sim.odeError().empty() ? "" : " (" + sim.odeError() + ")"));
            return;
        }
        const sim::TraceSample s = recorder.sample(table.refs_deg[i]);
        appendChannels(s, sim.setup(), legs, out.simulated);
        // NaN in the simulation is a failed replay (a large error), never a skipped sample:
        // only the measurement's NaN means "not measured".
        for (const auto& [name, values] : out.simulated)
            if (values.size() == i + 1 && !std::isfinite(values.back())) {
                out.blewUp = true;
                out.warnings.push_back(e.id + ": the simulation produced a non-finite " + name +
                                       " at t = " + std::to_string(table.t_s[i]) + " s");
                return;
            }
        if (firstPass) {
            out.t_s.push_back(table.t_s[i]);
            out.context.qdot_deg_s.emplace_back();
            out.context.torque_nm.emplace_back();
            out.context.footContact.push_back(s.footContact);
        }
        for (int j = 0; j < robot::kJoints; ++j)
            if (legs[j / robot::kJointsPerLeg]) {
                out.context.qdot_deg_s[i][j] = sim.sensors().qdot_rad_s[j] * kDegPerRad;
                out.context.torque_nm[i][j] = s.torque_nm[j];
            }
    }
}

} // namespace

void requireSimulatedSetups(const Dataset& data) {
    for (size_t i = 0; i < data.experiments.size(); ++i)
        if (data.experiments[i].setup == Setup::Bench)
            throwInputError((std::filesystem::path(data.folder) / kDatasetFileName).string(),
                            "experiments[" + std::to_string(i) + "].setup",
                            "the bench setup (a servo on a pendulum) is simulated by the bench "
                            "model only: compare or identify a data set of bench experiments "
                            "alone; diagnose does not handle bench data yet",
                            "\"bench\"");
}

ExperimentReplay ReplaySession::replay(const Experiment& e) {
    ExperimentReplay out;
    out.id = e.id;
    if (e.setup == Setup::Bench)
        throwInputError(e.path, "setup",
                        "the bench setup (a servo on a pendulum) is replayed by the bench model "
                        "(ident/bench_compare.h), not the robot's",
                        "\"bench\"");
    if (e.table.rows() == 0)
        return out;
    // A fatal ODE error while building a world fails this replay only (sim/ode_thread.h).
    auto failed = [&](const sim::OdeError& error) {
        out.blewUp = true;
        out.warnings.push_back(e.id + ": the simulation could not start (" + error.what() + ")");
    };
    if (e.setup == Setup::Floor) {
        try {
            if (!floor_)
                floor_ = std::make_unique<sim::Simulator>(model_, sim::Setup::Floor);
        } catch (const sim::OdeError& error) {
            failed(error);
            return out;
        }
        floor_->reset();
        runRows(*floor_, e, sim::kAllLegs, out, true);
        if (!floor_->odeError().empty())
            floor_.reset(); // never reused after an ODE error
        return out;
    }
    // On the stand the trunk is clamped and the legs do not interact: each needed leg runs
    // in a world of its own (three bodies instead of nineteen: a far smaller LCP).
    const sim::LegMask needed = options_.allLegs ? sim::kAllLegs : legsNeeded(e);
    bool first = true;
    for (int leg = 0; leg < robot::kLegs && !out.blewUp; ++leg) {
        if (!needed[leg])
            continue;
        sim::LegMask one{};
        one[leg] = true;
        std::unique_ptr<sim::Simulator> sim;
        try {
            sim = std::make_unique<sim::Simulator>(model_, sim::Setup::Stand, 0.5, one);
        } catch (const sim::OdeError& error) {
            failed(error);
            return out;
        }
        runRows(*sim, e, one, out, first);
        first = false;
    }
    return out;
}

std::vector<size_t> floorFirstOrder(const std::vector<const Experiment*>& experiments) {
    std::vector<size_t> order(experiments.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return experiments[a]->setup == Setup::Floor && experiments[b]->setup != Setup::Floor;
    });
    return order;
}

bool replayAll(const sim::SimModel& model, const std::vector<const Experiment*>& experiments,
               int threads, const ReplayOptions& options,
               const std::function<bool(size_t, ExperimentReplay&&)>& onReplayed) {
    const int t = threads > 0 ? threads : defaultThreadCount();
    const std::vector<size_t> order = floorFirstOrder(experiments);
    std::vector<std::unique_ptr<ReplaySession>> sessions(static_cast<size_t>(t));
    std::atomic<bool> stopped{false};
    parallelFor(order.size(), t, [&](size_t k, int worker) {
        if (stopped)
            return;
        if (!sessions[worker])
            sessions[worker] = std::make_unique<ReplaySession>(model, options);
        const size_t i = order[k];
        if (!onReplayed(i, sessions[worker]->replay(*experiments[i])))
            stopped = true;
    });
    return !stopped;
}

} // namespace gs::ident
