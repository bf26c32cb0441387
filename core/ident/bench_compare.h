#pragma once
// Replay and comparison of bench experiments (setup `bench`, docs/bench-setup.md) in the
// bench model (sim/bench_simulator.h): the goal positions and torque enable of the data are
// the inputs, the simulated pendulum angle is compared with the measured one, and the error
// is the mean absolute angle error in radians (the measure the bench's data authors report).
#include "ident/dataset.h"
#include "sim/bench_model.h"

#include <string>
#include <vector>

namespace gs::ident {

/// True if every experiment of the data set is a bench experiment (and there is one).
bool isBenchDataset(const Dataset& data);

struct BenchReplay {
    std::string id;
    std::vector<double> t_s;
    std::vector<double> simulated_deg; // q1_1 of the model, one per row
    std::vector<double> motorTorque_nm;
    bool blewUp = false;
};

/// Replays one bench experiment: starts at the first measured angle (and servo_speed if
/// present), then per row applies ref1_1 as the goal, servo_torque_enable (default on) — both
/// as recorded the model's command delay earlier (goal interpolated in time) —, the
/// model's supply (bench.vin_v or servo_volts) and the experiment's kp, and records the angle
/// before stepping to the next row. Throws gs::InputError naming the experiment for a
/// non-bench experiment or one without its bench conditions or q1_1.
BenchReplay replayBench(const sim::BenchModel& model, const Experiment& experiment);

struct BenchExperimentError {
    std::string id, trajectory;
    double kp = 0, mass_kg = 0, length_m = 0;
    size_t samples = 0;      // rows with a measured angle
    double angleMae_rad = 0; // mean |simulated - measured| over those rows
    double angleMax_rad = 0;
    bool blewUp = false;
};

struct BenchComparison {
    std::string model;
    std::string friction;    // bam's name of the model's friction effects ("m1".."m6", "custom")
    std::string effects;     // the enabled effects, "+"-joined
    double angleMae_rad = 0; // over every sample of every experiment
    double angleMaeOfExperiments_rad = 0; // mean of the experiments' MAE
    size_t samples = 0;
    std::vector<BenchExperimentError> experiments;
    std::vector<BenchReplay> replays;
    double wall_s = 0;
};

BenchComparison compareBench(const sim::BenchModel& model, const Dataset& data, int threads = 0);

} // namespace gs::ident
