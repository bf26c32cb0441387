// gaitstudio-cli bench [--engine E] [--json]: each engine's evaluation speed against a plain
// loop of that engine (ODE; MuJoCo when built), one thread and all threads, measured in the
// same run so the ratios hold on any machine.
#include "bench_reference.h"
#include "cli_output.h"
#include "engine_option.h"
#ifdef GS_HAVE_MUJOCO
#include "bench_reference_mujoco.h"
#endif
#include "common/resources.h"
#include "evaluation/gait_evaluator.h"
#include "gait/gait_file.h"

#include <chrono>
#include <sstream>
#include <thread>

namespace gs::cli {

namespace {

struct BenchArgs {
    bool json = false;
    int evaluations = 12;
    int threads = 0;
    std::string gaitPath;
    std::string engine;
};

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Evaluations per second with `threads` workers, each with its own evaluator.
double evaluationsPerSecond(const sim::SimModel& model, const gait::Gait& gait, int threads,
                            int perThread, double* speed) {
    std::vector<std::thread> pool;
    std::vector<double> speeds(static_cast<size_t>(threads));
    // Build the evaluators (world construction and settling) outside the timed part.
    std::vector<std::unique_ptr<evaluation::GaitEvaluator>> evaluators(
        static_cast<size_t>(threads));
    for (int t = 0; t < threads; ++t)
        pool.emplace_back(
            [&, t] { evaluators[t] = std::make_unique<evaluation::GaitEvaluator>(model); });
    for (auto& th : pool)
        th.join();
    pool.clear();
    const auto t0 = Clock::now();
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int i = 0; i < perThread; ++i)
                speeds[t] = evaluators[t]->evaluate(gait).speed_mps;
        });
    for (auto& th : pool)
        th.join();
    const double wall = seconds(t0);
    if (speed)
        *speed = speeds[0];
    return threads * perThread / wall;
}

struct Figures {
    Json json;
    std::string human;
};

std::vector<std::array<double, 18>> referenceSchedule(const gait::Gait& gait,
                                                      const robot::LegStateTable& table) {
    std::vector<std::array<double, 18>> refs;
    for (int s = 0; s < 16; ++s)
        refs.push_back(gait.referencesAt(s, table));
    return refs;
}

/// The ODE engine against the plain ODE loop (the figures and keys of the bench before the
/// MuJoCo engine).
Figures odeFigures(const sim::SimModel& model, const gait::Gait& gait, int n, int threads) {
    // Raw stepping rate of the studio simulator, one thread.
    evaluation::GaitEvaluator evaluator(model);
    const auto table = robot::makeLegStateTable(model.robot);
    sim::Simulator& sim = evaluator.simulator();
    sim.reset();
    const int steps = 4000;
    auto t0 = Clock::now();
    for (int i = 0; i < steps; ++i) {
        if (i % 100 == 0)
            sim.setReferences(gait.referencesAt(i / 100, table));
        sim.step();
    }
    const double stepsPerS = steps / seconds(t0);

    // The plain ODE loop with the same robot and gait.
    ReferenceRobot ref;
    ref.refs_deg = referenceSchedule(gait, table);
    runReferenceLoop(ref, 1); // warm-up
    t0 = Clock::now();
    const double refDistance = runReferenceLoop(ref, n);
    const double refRate = n / seconds(t0);

    double speedExact = 0;
    evaluationsPerSecond(model, gait, 1, 1, nullptr); // warm-up
    const double rate1 = evaluationsPerSecond(model, gait, 1, n, &speedExact);
    const double rateAll = evaluationsPerSecond(model, gait, threads, n, nullptr);

    sim::SimModel quick = model;
    quick.solver.stepper = sim::Stepper::Quick;
    double speedQuick = 0;
    const double rateQuick = evaluationsPerSecond(quick, gait, 1, n, &speedQuick);
    sim::SimModel halfStep = model;
    halfStep.solver.step_s = 0.0005;
    double speedHalf = 0;
    evaluationsPerSecond(halfStep, gait, 1, 2, &speedHalf);

    Figures f;
    f.json = {
        {"steps_per_s", stepsPerS},
        {"evaluations_per_s_1t", rate1},
        {"evaluations_per_s_all", rateAll},
        {"speedup_all_vs_1t", rateAll / rate1},
        {"reference_evaluations_per_s", refRate},
        {"reference_distance_m", refDistance},
        {"cost_vs_reference", refRate / rate1},
        {"stepper", "exact (dWorldStep), 1 ms"},
        {"quickstep_evaluations_per_s_1t", rateQuick},
        {"speed_mps_exact", speedExact},
        {"speed_mps_quickstep_20it", speedQuick},
        {"speed_mps_half_step", speedHalf},
    };
    std::ostringstream h;
    h.precision(3);
    h << "  ODE simulator steps/s (1 thread) " << stepsPerS << "\n"
      << "  ODE evaluations/s, 1 thread      " << rate1 << "\n"
      << "  ODE evaluations/s, " << threads << " threads    " << rateAll << "  (" << rateAll / rate1
      << "x)\n"
      << "  plain ODE loop evaluations/s     " << refRate << "  (studio costs " << refRate / rate1
      << "x the plain loop)\n"
      << "  quickstep (20 it) evaluations/s  " << rateQuick << "\n"
      << "  tripod speed: exact " << speedExact << " m/s, quickstep " << speedQuick
      << " m/s, half step " << speedHalf << " m/s\n";
    f.human = h.str();
    return f;
}

#ifdef GS_HAVE_MUJOCO
/// A MuJoCo evaluation costs about a sixth of an ODE one: six times as many keep its timed
/// windows as long as ODE's, so thread start-up and scheduling noise weigh the same in both.
constexpr int kMujocoEvaluationsPerOde = 6;

/// The MuJoCo engine against the plain MuJoCo loop over the same MJCF model.
Figures mujocoFigures(const sim::SimModel& odeModel, const gait::Gait& gait, int odeN,
                      int threads) {
    const int n = odeN * kMujocoEvaluationsPerOde;
    sim::SimModel model = odeModel;
    model.engine = sim::Engine::Mujoco;
    ReferenceRobot ref;
    ref.refs_deg = referenceSchedule(gait, robot::makeLegStateTable(model.robot));
    runMujocoReferenceLoop(model, ref, 1); // warm-up
    auto t0 = Clock::now();
    const double refDistance = runMujocoReferenceLoop(model, ref, n);
    const double refRate = n / seconds(t0);
    double speed = 0;
    evaluationsPerSecond(model, gait, 1, 1, nullptr); // warm-up
    const double rate1 = evaluationsPerSecond(model, gait, 1, n, &speed);
    const double rateAll = evaluationsPerSecond(model, gait, threads, n, nullptr);
    Figures f;
    f.json = {
        {"mujoco_evaluations_per_s_1t", rate1},
        {"mujoco_evaluations_per_s_all", rateAll},
        {"mujoco_speedup_all_vs_1t", rateAll / rate1},
        {"mujoco_reference_evaluations_per_s", refRate},
        {"mujoco_reference_distance_m", refDistance},
        {"mujoco_cost_vs_reference", refRate / rate1},
        {"speed_mps_mujoco", speed},
        {"mujoco_evaluations", n},
    };
    std::ostringstream h;
    h.precision(3);
    h << "  MuJoCo evaluations/s, 1 thread   " << rate1 << "\n"
      << "  MuJoCo evaluations/s, " << threads << " threads " << rateAll << "  (" << rateAll / rate1
      << "x)\n"
      << "  plain MuJoCo loop evaluations/s  " << refRate << "  (studio costs " << refRate / rate1
      << "x the plain loop)\n"
      << "  tripod speed on MuJoCo " << speed << " m/s\n";
    f.human = h.str();
    return f;
}
#endif

int runBench(const BenchArgs& a) {
    const sim::SimModel model = sim::defaultModel();
    const gait::Gait gait =
        gait::loadGait(a.gaitPath.empty() ? resourcePath("gaits/hand-tripod.json") : a.gaitPath);
    const int threads = a.threads > 0
                            ? a.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const int n = std::max(2, a.evaluations);
    sim::SimModel only = model;
    applyEngine(only, a.engine); // --engine: that engine alone; default both (when built)
    const bool ode = a.engine.empty() || only.engine == sim::Engine::Ode;
    const bool mujoco = sim::engineAvailable(sim::Engine::Mujoco) &&
                        (a.engine.empty() || only.engine == sim::Engine::Mujoco);
    Json out = {
        {"gait", gait.name}, {"evaluation_s", 1.6}, {"threads", threads}, {"evaluations", n}};
    std::string human = "bench: " + gait.name + ", 1.6 s evaluations, floor, full robot\n";
    std::vector<Figures> parts;
    if (ode)
        parts.push_back(odeFigures(model, gait, n, threads));
#ifdef GS_HAVE_MUJOCO
    if (mujoco)
        parts.push_back(mujocoFigures(model, gait, n, threads));
#endif
    for (const Figures& f : parts) {
        out.update(f.json);
        human += f.human;
    }
    if (ode && mujoco) {
        const double cost = out["evaluations_per_s_1t"].get<double>() /
                            out["mujoco_evaluations_per_s_1t"].get<double>();
        const double ratio =
            out["speed_mps_mujoco"].get<double>() / out["speed_mps_exact"].get<double>();
        out["ode_cost_vs_mujoco"] = 1.0 / cost;
        out["speed_ratio_mujoco_vs_ode"] = ratio;
        std::ostringstream h;
        h.precision(3);
        h << "  an ODE evaluation costs " << 1.0 / cost
          << "x a MuJoCo one; tripod speed MuJoCo/ODE " << ratio << "\n";
        human += h.str();
    }
    emit(a.json, out, human);
    return kExitOk;
}

} // namespace

void addBenchCommand(CLI::App& app, std::function<int()>& selected) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* sub =
        app.add_subcommand("bench", "Measure simulation speed against plain ODE and MuJoCo loops");
    sub->add_option(
        "--evaluations", args->evaluations,
        "ODE evaluations per measurement, per thread (default 12; MuJoCo runs 6x as many)");
    sub->add_option("--threads", args->threads, "Threads for the all-cores figure (default: all)");
    sub->add_option("--gait", args->gaitPath, "Gait to walk (default: the bundled hand tripod)");
    sub->add_option("--engine", args->engine,
                    "Time one engine only: ode or mujoco (default: both, when built)");
    sub->add_flag("--json", args->json, "One JSON object on stdout");
    sub->callback([args, &selected] { selected = [args] { return runBench(*args); }; });
}

} // namespace gs::cli
