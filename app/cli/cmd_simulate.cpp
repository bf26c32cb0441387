// gaitstudio-cli simulate GAIT.json [--time S] [--model MODEL.json] [--json]
#include "cli_output.h"
#include "common/error.h"
#include "engine_option.h"
#include "evaluation/gait_evaluator.h"
#include "gait/gait_file.h"
#include "sim/model.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace gs::cli {

namespace {

struct SimulateArgs {
    std::string gaitPath;
    std::string modelPath;
    double time_s = 1.6;
    std::string solver;
    std::string engine;
    bool json = false;
};

/// --solver: re-simulate with a second integrator setting to see whether a result lives on a
/// solver artefact.
void applySolver(sim::SimModel& model, const std::string& solver) {
    if (solver.empty() || solver == "model")
        return;
    if (solver == "exact") {
        model.solver.stepper = sim::Stepper::Exact;
    } else if (solver == "half-step") {
        model.solver.stepper = sim::Stepper::Exact;
        model.solver.step_s = 0.5 * model.robot.simStep_s;
    } else if (solver == "quick") {
        model.solver.stepper = sim::Stepper::Quick;
    } else {
        throwInputError("", "--solver", "must be model, exact, half-step or quick", solver);
    }
}

int runSimulate(const SimulateArgs& a) {
    if (!(a.time_s > 0) || !std::isfinite(a.time_s))
        throwInputError("", "--time", "must be a positive number of seconds",
                        std::to_string(a.time_s));
    if (a.time_s > 600)
        throwInputError("", "--time", "at most 600 s", std::to_string(a.time_s));
    sim::SimModel model = a.modelPath.empty() ? sim::defaultModel() : sim::loadModel(a.modelPath);
    applySolver(model, a.solver);
    applyEngine(model, a.engine);
    const gait::Gait gait = gait::loadGait(a.gaitPath, model.robot.range_deg);
    const auto t0 = std::chrono::steady_clock::now();
    evaluation::GaitEvaluator evaluator(model);
    const sim::RunResult r = evaluator.evaluate(gait, a.time_s);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Json out = {
        {"gait", gait.name},
        {"model", model.name},
        {"time_s", a.time_s},
        {"solver", a.solver.empty() ? "model" : a.solver},
        {"distance_m", r.distance_m},
        {"lateral_m", r.lateral_m},
        {"yaw_deg", r.yaw_deg},
        {"speed_mps", r.speed_mps},
        {"fell", r.fell},
        {"trunk_contact_s", r.trunkContact_s},
        {"min_support_legs", r.minSupportLegs},
        {"grid_min_support_legs", r.gridMinSupportLegs},
        {"max_torque_nm", r.maxTorque_nm},
        {"self_collision", r.selfCollision},
        {"feasible", r.feasible},
        {"reasons", r.reasons},
        {"warnings", r.warnings},
        {"max_tilt_deg", r.maxTilt_deg},
        {"wall_s", wall},
    };
    if (model.engine != sim::Engine::Ode) // the ODE engine's output is as before engines
        out["engine"] = sim::engineName(model.engine);
    std::ostringstream h;
    h.precision(4);
    h << gait.name << " on " << model.name
      << (model.engine == sim::Engine::Ode ? "" : " (" + sim::engineName(model.engine) + ")")
      << " for " << a.time_s << " s:\n"
      << "  distance " << r.distance_m << " m, speed " << r.speed_mps << " m/s, lateral "
      << r.lateral_m << " m, yaw " << r.yaw_deg << " deg\n"
      << "  fewest legs on the ground " << r.minSupportLegs << ", peak torque " << r.maxTorque_nm
      << " N m\n"
      << "  " << (r.feasible ? "feasible" : "NOT feasible") << "\n";
    for (const auto& why : r.reasons)
        h << "    - " << why << "\n";
    for (const auto& w : r.warnings)
        h << "  warning: " << w << "\n";
    emit(a.json, out, h.str());
    return kExitOk;
}

} // namespace

void addSimulateCommand(CLI::App& app, std::function<int()>& selected) {
    auto args = std::make_shared<SimulateArgs>();
    CLI::App* sub = app.add_subcommand("simulate", "Walk a gait in the simulator and judge it");
    sub->add_option("gait", args->gaitPath, "Gait file (JSON)")->required();
    sub->add_option("--time", args->time_s, "Simulated time in seconds (Ts, default 1.6)");
    sub->add_option("--model", args->modelPath, "Model file (default: bundled Ragno, no effects)");
    sub->add_option("--solver", args->solver,
                    "Integrator: model (default), exact, half-step (exact at half the step) or "
                    "quick (quickstep)");
    addEngineOption(sub, args->engine);
    sub->add_flag("--json", args->json, "One JSON object on stdout");
    sub->callback([args, &selected] { selected = [args] { return runSimulate(*args); }; });
}

} // namespace gs::cli
