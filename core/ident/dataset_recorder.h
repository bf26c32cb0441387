#pragma once
// Live recording of one experiment into a data set folder, row by row. Built so that a crash
// loses nothing already appended: the experiment's entry goes into dataset.json (marked
// "incomplete": true) when the recording opens, each row reaches the file with one write(2)
// as it arrives (so it survives the process dying) and is fdatasync'ed every few rows (so it
// survives a power cut), and finish(true) clears the mark. A recording that never finished
// loads as an experiment with `incomplete == true` and the rows written so far.
#include "ident/dataset.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gs::ident {

struct RecordingSpec {
    std::string folder;    // data set folder; created if missing
    Experiment experiment; // id, title, file, setup, score, channels, weight (table unused)
    /// Known measured column names, in the order appendRow receives their values. The file
    /// lists them in canonical order. Every channel of the experiment must be among them.
    std::vector<std::string> measuredColumns;
    std::string robot = "ragno-v1"; // written only when dataset.json does not exist yet
    std::string description;        // likewise
    bool overwrite = false;         // replace an existing CSV file (and entry) of that name
    size_t syncEveryRows = 100;     // fdatasync after this many rows; 0 = only at finish
};

class ExperimentRecorder {
public:
    /// Creates <folder>/<file> with a comment line and the header, and adds (or replaces, by
    /// id) the experiment's entry in dataset.json, marked incomplete. Throws
    /// std::invalid_argument for a bad spec, gs::InputError for an unusable existing
    /// dataset.json, std::runtime_error if a file cannot be written or the CSV exists already
    /// (without `overwrite`).
    explicit ExperimentRecorder(RecordingSpec spec);
    /// Closes the file; an unfinished recording stays marked incomplete.
    ~ExperimentRecorder();
    ExperimentRecorder(const ExperimentRecorder&) = delete;
    ExperimentRecorder& operator=(const ExperimentRecorder&) = delete;

    /// Writes one row. `measured` holds one value per RecordingSpec::measuredColumns, NaN for
    /// "not measured here". Throws std::invalid_argument (t not strictly increasing at the
    /// file's 1 us resolution, a non-finite t or reference, an infinite measurement, a wrong
    /// count) and std::logic_error after finish(); nothing is written then. A failed write or
    /// sync (full disk) throws std::runtime_error naming the file; every later row is refused.
    void appendRow(double t_s, const robot::JointArray& refs_deg,
                   const std::vector<double>& measured);

    /// Syncs and closes the CSV, then rewrites the entry in dataset.json atomically, with
    /// "incomplete": true unless `complete` (and unless a write, sync or close of the CSV
    /// failed). Throws std::runtime_error naming the file when the CSV could not be synced or
    /// closed or dataset.json not rewritten: the entry then stays marked incomplete and the
    /// rows already written stay loadable. Calling it twice is a std::logic_error.
    void finish(bool complete);

    size_t rows() const { return rows_; }
    bool finished() const { return finished_; }
    const std::string& csvPath() const { return csvPath_; }
    const std::string& datasetJsonPath() const { return jsonPath_; }

private:
    void writeAll(const std::string& text);
    void sync();
    std::string closeFile(); ///< "" or what failed

    RecordingSpec spec_;
    std::vector<size_t> order_; // file position -> index into `measured`
    std::string csvPath_;
    std::string jsonPath_;
    int fd_ = -1;
    size_t rows_ = 0;
    size_t unsynced_ = 0;
    bool finished_ = false;
    bool failed_ = false; // a write or sync failed: the file may end in a cut row
    bool hasLastT_ = false;
    double lastT_ = 0; // as printed (rounded to 1 us)
};

} // namespace gs::ident
