#include "engine_option.h"
#include "sim/engine.h"

namespace gs::cli {

void addEngineOption(CLI::App* sub, std::string& engine) {
    sub->add_option("--engine", engine,
                    "Physics engine: ode (the paper's, default) or mujoco (when built with it)");
}

void applyEngine(sim::SimModel& model, const std::string& engine) {
    if (!engine.empty())
        sim::selectEngine(model, engine, "--engine");
}

} // namespace gs::cli
