// libFuzzer target: the data-set manifest (dataset.json) reader, ident::parseDataset, with
// the experiment CSVs it names, and the recorder's rewrite of the manifest. The input is the
// dataset.json text, then NUL-separated CSV texts handed out in the order the reader asks for
// files (none: every file is missing). Invariants: bad input throws gs::InputError only, with
// a one-line message; a data set that loads has unique ids, non-negative weights, bench
// conditions exactly for bench experiments and every scored channel in its table; the
// recorder reads the same manifest (detail::parseDatasetDocument), and the manifest it
// rewrites with every experiment's entry loads again to the same experiments.
#include "common/error.h"
#include "ident/dataset.h"
#include "ident/dataset_json.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <string>
#include <vector>

using namespace gs::ident;

namespace {
void check(bool ok, const char* what, const std::string& detail = {}) {
    if (!ok) {
        std::fprintf(stderr, "fuzz_dataset_manifest: %s %s\n", what, detail.c_str());
        std::abort();
    }
}

const char* kJson = "fz/dataset.json";

struct Input {
    std::string json;
    std::vector<std::string> csvs;
};

Input split(const uint8_t* data, size_t size) {
    Input in;
    std::string* part = &in.json;
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            in.csvs.emplace_back();
            part = &in.csvs.back();
        } else {
            *part += char(data[i]);
        }
    }
    return in;
}

/// Loads `json` with the CSVs handed out in call order; nullopt for an InputError.
std::optional<Dataset> load(const std::string& json, const std::vector<std::string>& csvs) {
    size_t next = 0;
    const CsvSource source = [&](const std::string&) -> std::optional<std::string> {
        if (csvs.empty())
            return std::nullopt;
        return csvs[next++ % csvs.size()];
    };
    try {
        return parseDataset(json, kJson, "fz", source);
    } catch (const gs::InputError& e) {
        const std::string message = e.what();
        check(!message.empty() && message.find('\n') == std::string::npos,
              "message empty or not one line:", message);
        return std::nullopt;
    }
}

void checkDataset(const Dataset& ds) {
    std::set<std::string> ids;
    for (const auto& x : ds.experiments) {
        check(ids.insert(x.id).second, "duplicate id accepted:", x.id);
        check(!x.id.empty() && !x.file.empty(), "empty id or file accepted");
        check(x.weight >= 0, "negative weight accepted");
        check(x.bench.has_value() == (x.setup == Setup::Bench), "bench conditions mismatch");
        for (const auto& c : x.channels)
            check(x.table.has(c), "scored channel missing from the table:", c);
    }
    for (const auto& w : ds.warnings)
        check(w.find('\n') == std::string::npos, "warning is not one line:", w);
}

/// What ExperimentRecorder does to the manifest: read it keeping every key, put entries.
void checkRewrite(const Input& in, const Dataset& ds) {
    detail::OrderedJson doc;
    try {
        doc = detail::parseDatasetDocument(in.json, kJson);
    } catch (const gs::InputError& e) {
        check(false, "the recorder refuses a manifest the loader took:", e.what());
    }
    for (const auto& x : ds.experiments)
        detail::putExperimentEntry(doc, x);
    const std::string text = detail::datasetDocumentText(doc);
    const std::optional<Dataset> again = load(text, in.csvs);
    check(again.has_value(), "the rewritten manifest does not load");
    check(again->experiments.size() == ds.experiments.size(), "experiments lost in the rewrite");
    for (size_t i = 0; i < ds.experiments.size(); ++i) {
        const Experiment& a = ds.experiments[i];
        const Experiment& b = again->experiments[i];
        check(a.id == b.id && a.title == b.title && a.file == b.file && a.setup == b.setup &&
                  a.score == b.score && a.channels == b.channels && a.weight == b.weight &&
                  a.incomplete == b.incomplete,
              "an experiment changed in the rewrite:", a.id);
    }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const Input in = split(data, size);
    const std::optional<Dataset> ds = load(in.json, in.csvs);
    if (!ds)
        return 0;
    checkDataset(*ds);
    checkRewrite(in, *ds);
    return 0;
}
