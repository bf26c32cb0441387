#include "engine_option.h"
#include "common/error.h"
#include "sim/engine.h"

namespace gs::cli {

void addEngineOption(CLI::App* sub, std::string& engine) {
    sub->add_option("--engine", engine,
                    "Physics engine: ode (the paper's, default) or mujoco (when built with it)");
}

void applyEngine(sim::SimModel& model, const std::string& engine) {
    if (engine.empty())
        return;
    model.engine = sim::parseEngine(engine, "--engine");
    if (!sim::engineAvailable(model.engine))
        throwInputError("", "--engine",
                        "this build has no MuJoCo engine (CMake did not find libmujoco-dev)",
                        engine);
}

} // namespace gs::cli
