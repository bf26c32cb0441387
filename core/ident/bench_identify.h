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
/// goal_rate_limit_rad_s, deadband_rad (the velocity servo's gain_per_s, omega_max_rad_s,
/// torque_limit_nm) and the bench effects' parameters, "<effect>.<key>" or the key alone
/// (sim/effects/servo_friction.h). The default list: the servo law's, q_offset_rad and the
/// enabled effects' parameters.
std::vector<std::string> benchFitParameterNames(const sim::BenchModel& model);

/// Which experiments are held out of the fit. Default: weight 0; if no experiment has weight
/// 0, those with kp 12 or 32 (a third of a bench series of kp 4, 8, 12, 16, 24, 32). Kp: the
/// listed gains (empty: 12 and 32), whatever the weights. Trajectory: every log of the listed
/// trajectories (empty: sin_sin, the sum of two sines; its kind of motion lies between the
/// chirp and the slow lifts the fit keeps), whatever the weights and gains.
struct BenchHoldOut {
    enum class By { Default, Kp, Trajectory };
    By by = By::Default;
    std::vector<double> kps;
    std::vector<std::string> trajectories;
};

/// Reads "kp", "kp=12,32", "trajectory", "trajectory=sin_sin,brutal" (the CLI's --hold-out);
/// throws gs::InputError naming `--hold-out` and the text otherwise.
BenchHoldOut parseBenchHoldOut(const std::string& text);
/// The canonical text of a hold-out ("kp=12,32", "trajectory=sin_sin"; "default").
std::string benchHoldOutText(const BenchHoldOut& holdOut);

struct BenchFitOptions {
    std::vector<std::string> parameters; // empty: kt, R, armature, q_offset_rad + the friction
                                         // model's parameters
    int maxEvaluations = 400;
    int threads = 0;
    BenchHoldOut holdOut;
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

/// The fit and held-out experiments' ids (BenchHoldOut's rule).
void benchSplit(const Dataset& data, std::vector<std::string>& fitIds,
                std::vector<std::string>& heldOutIds, const BenchHoldOut& holdOut = {});

/// Throws gs::InputError for an unknown parameter name or a data set without bench data.
BenchFitResult identifyBench(const sim::BenchModel& start, const Dataset& data,
                             const BenchFitOptions& options);

} // namespace gs::ident
