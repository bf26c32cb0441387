#pragma once
// Identification of the bench model's servo and friction parameters from bench experiments
// (Nelder-Mead in the parameters' normalised bounds; error = mean absolute angle error over
// every sample of the fit experiments, ident/bench_compare.h).
#include "common/progress.h"
#include "ident/bench_compare.h"

#include <functional>
#include <string>
#include <vector>

namespace gs::ident {

/// Parameter names a bench fit accepts: kt, R, armature, q_offset_rad, command_delay_s,
/// goal_rate_limit_rad_s and the friction parameters of sim/servo/friction.h.
std::vector<std::string> benchFitParameterNames(const sim::BenchModel& model);

/// Experiments held out of the fit: weight 0; if no experiment has weight 0, those with kp 12
/// or 32 (a third of a bench series of kp 4, 8, 12, 16, 24, 32).
struct BenchFitOptions {
    std::vector<std::string> parameters; // empty: kt, R, armature, q_offset_rad + the friction
                                         // model's parameters
    int maxEvaluations = 400;
    int threads = 0;
    /// done: evaluations; total: maxEvaluations; best: the best mean angle error (rad).
    ProgressCallback progress;
};

struct BenchFitParameter {
    std::string name, unit;
    double start = 0, value = 0, min = 0, max = 0;
};

struct BenchFitResult {
    sim::BenchModel model;
    std::vector<BenchFitParameter> parameters;
    std::vector<std::string> fitIds, heldOutIds;
    double fitBefore_rad = 0, fitAfter_rad = 0;
    double heldOutBefore_rad = 0, heldOutAfter_rad = 0;
    int evaluations = 0;
    double wall_s = 0;
};

/// Throws gs::InputError for an unknown parameter name or a data set without bench data.
BenchFitResult identifyBench(const sim::BenchModel& start, const Dataset& data,
                             const BenchFitOptions& options);

} // namespace gs::ident
