#include "ident/dataset_recorder.h"
#include "common/atomic_file.h"
#include "common/io_fault.h"
#include "ident/dataset_json.h"
#include "ident/dataset_text.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace gs::ident {

namespace {

[[noreturn]] void badSpec(const RecordingSpec& spec, const std::string& message) {
    throw std::invalid_argument("ExperimentRecorder: experiment " + spec.experiment.id + ": " +
                                message);
}

void checkSpec(const RecordingSpec& spec) {
    const Experiment& x = spec.experiment;
    if (spec.folder.empty())
        badSpec(spec, "no data set folder given");
    if (x.id.empty())
        throw std::invalid_argument("ExperimentRecorder: the experiment has an empty id");
    const fs::path file(x.file);
    if (x.file.empty() || file.is_absolute())
        badSpec(spec,
                "file must be a path relative to the data set folder (is \"" + x.file + "\")");
    for (const auto& part : file)
        if (part == "..")
            badSpec(spec, "file must stay inside the data set folder (is \"" + x.file + "\")");
    if (!std::isfinite(x.weight) || x.weight < 0)
        badSpec(spec, "weight must be finite and zero or positive");
    std::set<std::string> columns;
    for (const auto& c : spec.measuredColumns) {
        if (!isKnownMeasuredColumn(c))
            badSpec(spec, "measured column " + c + " is not one of the spec's names");
        if (!columns.insert(c).second)
            badSpec(spec, "measured column " + c + " given twice");
    }
    for (const auto& c : x.channels)
        if (!columns.count(c))
            badSpec(spec, "channel " + c + " is not among the recorded measured columns");
}

} // namespace

ExperimentRecorder::ExperimentRecorder(RecordingSpec spec) : spec_(std::move(spec)) {
    checkSpec(spec_);
    spec_.experiment.table = {};
    const fs::path root(spec_.folder);
    csvPath_ = (root / spec_.experiment.file).string();
    jsonPath_ = (root / kDatasetFileName).string();

    // The file lists the measured columns in canonical order.
    order_.resize(spec_.measuredColumns.size());
    for (size_t i = 0; i < order_.size(); ++i)
        order_[i] = i;
    std::sort(order_.begin(), order_.end(), [&](size_t a, size_t b) {
        return canonicalChannelIndex(spec_.measuredColumns[a]) <
               canonicalChannelIndex(spec_.measuredColumns[b]);
    });
    std::vector<std::string> fileColumns;
    for (size_t i : order_)
        fileColumns.push_back(spec_.measuredColumns[i]);

    // Check an existing dataset.json before touching anything.
    std::error_code ec;
    fs::create_directories(fs::path(csvPath_).parent_path(), ec);
    if (!fs::is_directory(fs::path(csvPath_).parent_path()))
        throw std::runtime_error(spec_.folder + ": cannot create the data set folder" +
                                 (ec ? " (" + ec.message() + ")" : std::string()));
    detail::OrderedJson doc = fs::exists(jsonPath_)
                                  ? detail::readDatasetDocument(jsonPath_)
                                  : detail::newDatasetDocument(spec_.robot, spec_.description);
    const fs::path ownFile = fs::path(spec_.experiment.file).lexically_normal();
    for (const auto& e : doc["experiments"]) {
        if (!e.is_object() || !e.contains("file") || !e["file"].is_string())
            continue;
        const bool sameId = e.contains("id") && e["id"] == spec_.experiment.id;
        if (!sameId && fs::path(e["file"].get<std::string>()).lexically_normal() == ownFile)
            badSpec(spec_, "file " + spec_.experiment.file + " belongs to experiment " +
                               (e.contains("id") ? e["id"].dump() : std::string("(no id)")) +
                               " of " + jsonPath_);
    }

    const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (spec_.overwrite ? O_TRUNC : O_EXCL);
    fd_ = ::open(csvPath_.c_str(), flags, 0644);
    if (fd_ < 0) {
        const int e = errno;
        throw std::runtime_error(csvPath_ + ": cannot create (" + std::strerror(e) + ")" +
                                 (e == EEXIST ? "; set overwrite to replace it" : ""));
    }
    try {
        const Experiment& x = spec_.experiment;
        std::string head = "# " + x.id + (x.title.empty() ? "" : ": " + x.title);
        std::replace(head.begin() + 1, head.end(), '\n', ' ');
        std::replace(head.begin() + 1, head.end(), '\r', ' ');
        writeAll(head + "\n# recording; setup " + setupName(x.setup) + "\n" +
                 detail::csvHeaderLine(fileColumns));
        sync();
        Experiment entry = x;
        entry.incomplete = true;
        detail::putExperimentEntry(doc, entry);
        writeFileAtomically(jsonPath_, detail::datasetDocumentText(doc));
    } catch (...) {
        ::close(fd_);
        fd_ = -1;
        ::unlink(csvPath_.c_str());
        throw;
    }
}

ExperimentRecorder::~ExperimentRecorder() {
    (void)closeFile(); // an unfinished recording stays marked incomplete anyway
}

void ExperimentRecorder::writeAll(const std::string& text) {
    if (!io::writeAll(fd_, text.data(), text.size())) {
        // The file may end in a part of this row now: no later row may follow it (the reader
        // takes a cut last row of an incomplete experiment as the end of the recording).
        failed_ = true;
        throw std::runtime_error(csvPath_ + ": write failed (" + std::strerror(errno) + ")");
    }
}

void ExperimentRecorder::sync() {
    unsynced_ = 0;
    if (fd_ >= 0 && io::fdatasync(fd_) != 0) {
        failed_ = true;
        throw std::runtime_error(csvPath_ + ": flushing to disk failed (" + std::strerror(errno) +
                                 ")");
    }
}

std::string ExperimentRecorder::closeFile() {
    if (fd_ < 0)
        return {};
    std::string error;
    if (io::fdatasync(fd_) != 0)
        error = csvPath_ + ": flushing to disk failed (" + std::strerror(errno) + ")";
    if (io::close(fd_) != 0 && error.empty())
        error = csvPath_ + ": closing failed (" + std::strerror(errno) + ")";
    fd_ = -1;
    return error;
}

void ExperimentRecorder::appendRow(double t_s, const robot::JointArray& refs_deg,
                                   const std::vector<double>& measured) {
    if (finished_)
        throw std::logic_error(csvPath_ + ": appendRow after finish()");
    if (failed_)
        throw std::runtime_error(csvPath_ + ": an earlier write failed; no more rows are taken");
    auto bad = [&](const std::string& message) {
        throw std::invalid_argument(csvPath_ + ": row " + std::to_string(rows_ + 1) + ": " +
                                    message);
    };
    if (!std::isfinite(t_s))
        bad("t is not finite");
    const double t = detail::roundedTime(t_s);
    if (hasLastT_ && !(t > lastT_))
        bad("t must be strictly increasing (" + detail::formatTime(t_s) + " after " +
            detail::formatTime(lastT_) + ")");
    for (int j = 0; j < robot::kJoints; ++j)
        if (!std::isfinite(refs_deg[static_cast<size_t>(j)]))
            bad(refColumnName(j) + " is not finite");
    if (measured.size() != spec_.measuredColumns.size())
        bad(std::to_string(measured.size()) + " measured values for " +
            std::to_string(spec_.measuredColumns.size()) + " columns");
    std::vector<double> row(order_.size());
    for (size_t c = 0; c < order_.size(); ++c) {
        row[c] = measured[order_[c]];
        if (std::isinf(row[c]))
            bad(spec_.measuredColumns[order_[c]] + " is infinite (NaN means \"not measured\")");
    }
    std::string line;
    detail::appendCsvRow(line, t_s, refs_deg, row);
    writeAll(line);
    ++rows_;
    lastT_ = t;
    hasLastT_ = true;
    if (spec_.syncEveryRows > 0 && ++unsynced_ >= spec_.syncEveryRows)
        sync();
}

void ExperimentRecorder::finish(bool complete) {
    if (finished_)
        throw std::logic_error(csvPath_ + ": finish() called twice");
    finished_ = true;
    const std::string closeError = closeFile();
    // A CSV that did not reach the disk whole stays marked incomplete, and the caller hears it.
    if (!closeError.empty() || failed_)
        complete = false;
    detail::OrderedJson doc = fs::exists(jsonPath_)
                                  ? detail::readDatasetDocument(jsonPath_)
                                  : detail::newDatasetDocument(spec_.robot, spec_.description);
    Experiment entry = spec_.experiment;
    entry.incomplete = !complete;
    detail::putExperimentEntry(doc, entry);
    // On failure dataset.json keeps the entry written at the start ("incomplete": true), so
    // the rows already in the CSV stay loadable.
    writeFileAtomically(jsonPath_, detail::datasetDocumentText(doc));
    if (!closeError.empty())
        throw std::runtime_error(closeError + "; the experiment stays marked incomplete");
}

} // namespace gs::ident
