#pragma once
// Pendulum-bench logs in the JSON layout that Rhoban's bam tool records (one servo turning a
// pendulum; docs/bench-setup.md) and their import into a measurement data set (setup
// `bench`, one experiment per log). Values in, values out: every error is a gs::InputError
// naming the file, the key ("entries[12].timestamp") and the offending value.
#include "ident/dataset.h"

#include <string>
#include <vector>

namespace gs::ident {

/// One log, in the log's own units (rad, rad/s, mA, V, deg C, s).
struct BenchLog {
    std::string file; // where it was read from (messages, BenchConditions::source)
    double mass_kg = 0;
    double length_m = 0;
    double kp = 0;
    double vin_v = 0; // the nominal supply the log names; input_volts is the measured one
    std::string trajectory;
    struct Entry {
        double timestamp_s = 0;
        double position_rad = 0; // measured, 0 = hanging down
        double goal_rad = 0;     // commanded
        bool torqueEnable = true;
        double speed_rad_s = 0;
        double current_ma = 0;
        double inputVolts_v = 0;
        double temp_c = 0;
    };
    std::vector<Entry> entries;
};

/// Reads a log file; `parseBenchLog` the same from text (`sourceName` names it in messages).
/// Required: mass, length, kp, vin (positive numbers; kp >= 0), trajectory (string), entries
/// (a non-empty array of objects, each with the eight keys above as finite numbers,
/// torque_enable true/false, timestamp strictly increasing). Other keys are ignored. Bare
/// NaN/Infinity tokens (Python's json writes them) are reported as non-finite values.
BenchLog readBenchLog(const std::string& path);
BenchLog parseBenchLog(const std::string& text, const std::string& sourceName);

/// The experiment of one log: t = timestamp, ref1_1 = goal (deg), q1_1 = position (deg),
/// the servo_* columns, score `trajectory` on q1_1, weight 1, the bench conditions kept.
Experiment benchExperiment(const BenchLog& log, const std::string& id);

/// A data set of the logs (robot "sts3215-bench", experiment ids from the file names, made
/// unique), ready for saveDataset.
Dataset importBenchLogs(const std::vector<std::string>& paths);

/// Degrees from the log's radians, exactly as the import converts them (tests compare with it).
double benchDegrees(double rad);

} // namespace gs::ident
