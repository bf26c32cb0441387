#pragma once
// --engine ode|mujoco on the commands that simulate: the physics engine the model runs on
// (SimModel::engine; sim/engine.h). Empty: the model's own (ODE unless its file names one).
#include "sim/model.h"

#include <CLI/CLI.hpp>
#include <string>

namespace gs::cli {

void addEngineOption(CLI::App* sub, std::string& engine);
/// Sets the model's engine; throws InputError for an unknown name or an engine this build
/// lacks.
void applyEngine(sim::SimModel& model, const std::string& engine);

} // namespace gs::cli
