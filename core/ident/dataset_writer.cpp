// saveDataset: checks the whole data set first, then writes every CSV and finally
// dataset.json, each atomically.
#include "common/atomic_file.h"
#include "ident/dataset.h"
#include "ident/dataset_json.h"
#include "ident/dataset_text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace gs::ident {

namespace {

[[noreturn]] void invalid(const Experiment& x, const std::string& message) {
    throw std::invalid_argument("saveDataset: experiment " + x.id + ": " + message);
}

/// Measured column names of the table in canonical order; throws for an unknown name.
std::vector<std::string> canonicalMeasured(const Experiment& x) {
    std::vector<std::string> names;
    for (const auto& [name, values] : x.table.measured) {
        if (!isKnownMeasuredColumn(name))
            invalid(x, "measured column " + name + " is not one of the spec's names");
        names.push_back(name);
    }
    std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
        return canonicalChannelIndex(a) < canonicalChannelIndex(b);
    });
    return names;
}

void checkFileName(const Experiment& x) {
    const fs::path p(x.file);
    if (x.file.empty() || p.is_absolute())
        invalid(x, "file must be a path relative to the data set folder (is \"" + x.file + "\")");
    for (const auto& part : p)
        if (part == "..")
            invalid(x, "file must stay inside the data set folder (is \"" + x.file + "\")");
}

void checkExperiment(const Experiment& x) {
    if (x.id.empty())
        throw std::invalid_argument("saveDataset: an experiment has an empty id");
    checkFileName(x);
    if (!std::isfinite(x.weight) || x.weight < 0)
        invalid(x, "weight must be finite and zero or positive (is " +
                       detail::formatValue(x.weight) + ")");
    if (x.setup == Setup::Bench && !x.bench)
        invalid(x, "a bench experiment needs its bench conditions (mass, length, kp, vin)");
    const ExperimentTable& t = x.table;
    const size_t n = t.t_s.size();
    if (t.refs_deg.size() != n)
        invalid(x, "refs_deg has " + std::to_string(t.refs_deg.size()) + " rows, t_s has " +
                       std::to_string(n));
    for (const auto& [name, values] : t.measured)
        if (values.size() != n)
            invalid(x, "column " + name + " has " + std::to_string(values.size()) +
                           " rows, t_s has " + std::to_string(n));
    canonicalMeasured(x);
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(t.t_s[i]))
            invalid(x, "t at row " + std::to_string(i) + " is not finite");
        if (i > 0 && !(detail::roundedTime(t.t_s[i]) > detail::roundedTime(t.t_s[i - 1])))
            invalid(x, "t is not strictly increasing at 1 us resolution at row " +
                           std::to_string(i) + " (" + detail::formatTime(t.t_s[i - 1]) + " then " +
                           detail::formatTime(t.t_s[i]) + ")");
        for (int j = 0; j < robot::kJoints; ++j)
            if (!std::isfinite(t.refs_deg[i][static_cast<size_t>(j)]))
                invalid(x, refColumnName(j) + " at row " + std::to_string(i) + " is not finite");
    }
    for (const auto& [name, values] : t.measured)
        for (size_t i = 0; i < n; ++i)
            if (std::isinf(values[i]))
                invalid(x, "column " + name + " at row " + std::to_string(i) +
                               " is infinite (NaN, written as an empty cell, means \"not "
                               "measured\")");
    for (const auto& c : x.channels) {
        if (!isKnownMeasuredColumn(c))
            invalid(x, "channel " + c + " is not a measured column name");
        if (!t.has(c))
            invalid(x, "channel " + c + " is not a column of its table");
    }
}

std::string oneLine(std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
}

} // namespace

std::string experimentCsvText(const Experiment& x) {
    const std::vector<std::string> names = canonicalMeasured(x);
    const ExperimentTable& t = x.table;
    std::string out = "# " + oneLine(x.id) + (x.title.empty() ? "" : ": " + oneLine(x.title)) +
                      "\n" + detail::csvHeaderLine(names);
    std::vector<const std::vector<double>*> columns;
    for (const auto& name : names)
        columns.push_back(&t.measured.at(name));
    std::vector<double> row(names.size());
    for (size_t i = 0; i < t.t_s.size(); ++i) {
        for (size_t c = 0; c < columns.size(); ++c)
            row[c] = (*columns[c])[i];
        detail::appendCsvRow(out, t.t_s[i], t.refs_deg[i], row);
    }
    return out;
}

void saveDataset(const Dataset& ds, const std::string& folder) {
    std::set<std::string> ids, files;
    for (const auto& x : ds.experiments) {
        checkExperiment(x);
        if (!ids.insert(x.id).second)
            invalid(x, "duplicate experiment id");
        if (!files.insert(fs::path(x.file).lexically_normal().string()).second)
            invalid(x, "file " + x.file + " is used by another experiment too");
    }

    const fs::path root(folder);
    std::error_code ec;
    fs::create_directories(root, ec);
    if (!fs::is_directory(root))
        throw std::runtime_error(folder + ": cannot create the data set folder" +
                                 (ec ? " (" + ec.message() + ")" : std::string()));

    detail::OrderedJson doc = detail::newDatasetDocument(ds.robot, ds.description);
    for (const auto& x : ds.experiments) {
        const fs::path csv = root / x.file;
        if (csv.has_parent_path())
            fs::create_directories(csv.parent_path(), ec);
        writeFileAtomically(csv.string(), experimentCsvText(x));
        doc["experiments"].push_back(detail::experimentEntry(x));
    }
    writeFileAtomically((root / kDatasetFileName).string(), detail::datasetDocumentText(doc));
}

} // namespace gs::ident
