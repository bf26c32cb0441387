#pragma once
// Measurement data sets (shared/spec/measurement-format.md, version 1): a folder with
// dataset.json and one CSV file per experiment. Values in, values out: loading validates
// everything and throws gs::InputError naming the file, the line and column (or the JSON
// key) and the offending value; non-fatal findings are returned as warnings.
#include "robot/robot.h"

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gs::ident {

inline constexpr const char* kDatasetFormat = "gait-measurements";
inline constexpr int kDatasetVersion = 1;
inline constexpr const char* kDatasetFileName = "dataset.json";

/// `stand`: trunk clamped on a stand, feet in the air; `floor`: robot free on a flat floor,
/// starting in the neutral pose at rest; `bench`: one servo turning a pendulum (an extension
/// of the spec, docs/bench-setup.md: the servo is joint 0, columns ref1_1 and q1_1).
enum class Setup { Stand, Floor, Bench };
/// `trajectory`: sum over samples of measured-vs-simulated distance of the channels (paper
/// eq. 7); `end_position`: trunk x-y distance at the last sample.
enum class Score { Trajectory, EndPosition };

std::string setupName(Setup setup); // "stand", "floor", "bench"
std::string scoreName(Score score); // "trajectory", "end_position"
std::optional<Setup> parseSetup(const std::string& text);
std::optional<Score> parseScore(const std::string& text);

/// The spec's measured columns in canonical order: q1_1..q6_3 (deg), foot1_x..foot6_z (m,
/// trunk frame), trunk_x|y|z (m, world), trunk_roll|pitch|yaw (deg), acc_x|y (m/s^2),
/// gyro_x|y|z (deg/s), then the bench columns of docs/bench-setup.md (servo_torque_enable,
/// servo_speed, servo_current, servo_volts, servo_temp). Saved files list their measured
/// columns in this order.
const std::vector<std::string>& knownMeasuredChannels();
bool isKnownMeasuredColumn(const std::string& name);
/// Position of a known measured column in knownMeasuredChannels(), or -1.
int canonicalChannelIndex(const std::string& name);
/// "ref<L>_<J>" for the joint index (L-1)*3 + (J-1), 0..17.
std::string refColumnName(int jointIndex);
/// "q<L>_<J>", the measured angle of the same joint.
std::string angleColumnName(int jointIndex);

/// The bench setup's own measured columns (docs/bench-setup.md), in canonical order:
/// torque enable (1 on, 0 off), speed (deg/s), current (A), supply voltage (V), temperature
/// (deg C). The pendulum angle is q1_1 (deg, 0 = hanging down), the goal position ref1_1.
inline constexpr const char* kBenchTorqueEnable = "servo_torque_enable";
inline constexpr const char* kBenchSpeed = "servo_speed";
inline constexpr const char* kBenchCurrent = "servo_current";
inline constexpr const char* kBenchVolts = "servo_volts";
inline constexpr const char* kBenchTemp = "servo_temp";
const std::vector<std::string>& benchMeasuredChannels();

/// The conditions of a bench experiment (dataset.json key "bench" of a `bench` entry).
struct BenchConditions {
    double mass_kg = 0;     // point mass at the arm's end
    double length_m = 0;    // axis to the point mass
    double kp = 0;          // the servo's P-gain register
    double vin_v = 0;       // nominal supply voltage the log names (measured: servo_volts)
    std::string trajectory; // the log's trajectory name (free text)
    std::string source;     // the log file it was imported from (free text)
};

/// One experiment's samples. Row i is (t_s[i], refs_deg[i], measured[name][i] ...).
struct ExperimentTable {
    /// The columns kept from the file, in header order: "t", the 18 refs and the known
    /// measured columns (a column with an unknown name is skipped with a warning).
    std::vector<std::string> columns;
    std::vector<double> t_s;                 // seconds from the start, strictly increasing
    std::vector<robot::JointArray> refs_deg; // ref<L>_<J> at (L-1)*3+(J-1), deg rel. neutral
    std::map<std::string, std::vector<double>> measured; // NaN = "not measured here"

    size_t rows() const { return t_s.size(); }
    /// True if the measured column `name` is present (t and refs are always present).
    bool has(const std::string& name) const;
    /// The measured column `name`; throws std::out_of_range naming the column.
    const std::vector<double>& column(const std::string& name) const;
};

struct Experiment {
    std::string id;
    std::string title; // optional in the file
    std::string file;  // as written in dataset.json, relative to the data-set folder
    std::string path;  // resolved CSV path (filled by loadDataset; used in messages)
    Setup setup = Setup::Stand;
    Score score = Score::Trajectory;
    std::vector<std::string> channels;    // measured columns the score uses
    double weight = 1.0;                  // c_j of paper eq. 8, >= 0
    bool incomplete = false;              // recording stopped early; written only when true
    std::optional<BenchConditions> bench; // required for (and only read with) Setup::Bench
    ExperimentTable table;
};

struct Dataset {
    std::string format = kDatasetFormat;
    int version = kDatasetVersion;
    std::string robot; // robot description id, e.g. "ragno-v1"
    std::string description;
    std::string folder; // the folder holding dataset.json (filled by loadDataset)
    std::vector<Experiment> experiments;
    std::vector<std::string> warnings; // non-fatal findings while loading, one line each

    const Experiment* find(const std::string& id) const;
    Experiment* find(const std::string& id);
    /// The same data set with only the experiments `ids`, in that order (a fit or held-out
    /// set); throws gs::InputError for an id it does not hold.
    Dataset subset(const std::vector<std::string>& ids) const;
};

/// Loads and validates a data set. `path` is the folder or its dataset.json. Throws
/// gs::InputError on the first error ("FILE: line N, column C: MESSAGE (value V)" for CSV
/// files, "FILE: experiments[2].setup: MESSAGE (value V)" for dataset.json).
Dataset loadDataset(const std::string& path);

/// Where parseDataset gets an experiment's CSV text: called with the file's path as the
/// manifest names it, resolved against the folder; std::nullopt when there is no such file.
using CsvSource = std::function<std::optional<std::string>(const std::string& path)>;

/// loadDataset without the disk: `jsonText` is the dataset.json text, `sourceName` names it
/// in messages, `folder` resolves the experiments' relative file names, `csvText` supplies
/// the CSV texts. Same checks, errors and warnings as loadDataset.
Dataset parseDataset(const std::string& jsonText, const std::string& sourceName,
                     const std::string& folder, const CsvSource& csvText);

/// Parses one experiment CSV text; `sourceName` is used in messages. Warnings are appended.
/// With `tolerateTruncatedLastLine` (an experiment marked incomplete) a last line without a
/// newline that has too few cells is dropped with a warning instead of being an error.
ExperimentTable parseExperimentCsv(const std::string& text, const std::string& sourceName,
                                   std::vector<std::string>* warnings = nullptr,
                                   bool tolerateTruncatedLastLine = false);

/// Writes dataset.json and every experiment's CSV into `folder` (created if missing), each
/// file atomically. Columns: t, ref1_1..ref6_3, then the measured columns in canonical order;
/// t with up to 6 decimals, other values in the shortest form that reads back exactly.
/// Throws std::invalid_argument if the data set is inconsistent (unequal column lengths,
/// t not strictly increasing, a channel that is not in the table, duplicate ids or files),
/// std::runtime_error if a file cannot be written.
void saveDataset(const Dataset& dataset, const std::string& folder);

/// The CSV text saveDataset writes for one experiment.
std::string experimentCsvText(const Experiment& experiment);

} // namespace gs::ident
