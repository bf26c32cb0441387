// libFuzzer target: the experiment CSV reader (ident::parseExperimentCsv). The first byte
// chooses whether a truncated last line is tolerated (an experiment marked incomplete); the
// rest is the CSV text. Invariants: bad input throws gs::InputError only, with a one-line
// message naming the file; a table that reads has t, the 18 refs and its measured columns of
// equal length, t finite and strictly increasing, refs finite, measured values finite or NaN
// ("not measured"); and the text saveDataset writes for it reads back to the same values
// (t at the writer's 1 us resolution).
#include "common/error.h"
#include "ident/dataset.h"
#include "ident/dataset_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace gs::ident;

namespace {
void check(bool ok, const char* what, const std::string& detail = {}) {
    if (!ok) {
        std::fprintf(stderr, "fuzz_dataset_csv: %s %s\n", what, detail.c_str());
        std::abort();
    }
}

bool same(double a, double b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

void checkTable(const ExperimentTable& t) {
    const size_t n = t.rows();
    check(t.refs_deg.size() == n, "refs and t differ in length");
    check(!t.columns.empty() && t.columns.front() != "" && !t.has("t"), "t kept as measured");
    for (size_t i = 0; i < n; ++i) {
        check(std::isfinite(t.t_s[i]), "t not finite");
        check(i == 0 || t.t_s[i] > t.t_s[i - 1], "t not strictly increasing");
        for (double r : t.refs_deg[i])
            check(std::isfinite(r), "a reference is not finite");
    }
    for (const auto& [name, values] : t.measured) {
        check(isKnownMeasuredColumn(name), "unknown measured column kept:", name);
        check(values.size() == n, "a measured column differs in length:", name);
        for (double v : values)
            check(!std::isinf(v), "an infinite measured value");
    }
}

/// Writes the table as saveDataset would and reads it back.
void checkRoundTrip(const ExperimentTable& t) {
    for (size_t i = 1; i < t.rows(); ++i)
        if (!(detail::roundedTime(t.t_s[i]) > detail::roundedTime(t.t_s[i - 1])))
            return; // finer than the writer's 1 us: saveDataset refuses such a table
    Experiment x;
    x.id = "fuzz";
    x.file = "fuzz.csv";
    x.table = t;
    const std::string text = experimentCsvText(x);
    ExperimentTable back;
    try {
        back = parseExperimentCsv(text, "written.csv");
    } catch (const gs::InputError& e) {
        check(false, "the written text does not read back:", e.what());
    }
    check(back.rows() == t.rows(), "row count changed in the round trip");
    check(back.measured.size() == t.measured.size(), "columns changed in the round trip");
    for (size_t i = 0; i < t.rows(); ++i) {
        check(back.t_s[i] == detail::roundedTime(t.t_s[i]), "t changed in the round trip");
        check(back.refs_deg[i] == t.refs_deg[i], "a reference changed in the round trip");
    }
    for (const auto& [name, values] : t.measured) {
        check(back.has(name), "a measured column was lost:", name);
        const std::vector<double>& b = back.column(name);
        for (size_t i = 0; i < values.size(); ++i)
            check(same(b[i], values[i]), "a measured value changed in the round trip:", name);
    }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    const bool tolerateTruncated = data[0] & 1;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    std::vector<std::string> warnings;
    ExperimentTable table;
    try {
        table = parseExperimentCsv(text, "exp.csv", &warnings, tolerateTruncated);
    } catch (const gs::InputError& e) {
        const std::string message = e.what();
        check(message.find("exp.csv") == 0, "message does not name the file:", message);
        check(message.find('\n') == std::string::npos, "message is not one line:", message);
        return 0;
    }
    for (const auto& w : warnings)
        check(w.find('\n') == std::string::npos, "warning is not one line:", w);
    checkTable(table);
    checkRoundTrip(table);
    return 0;
}
