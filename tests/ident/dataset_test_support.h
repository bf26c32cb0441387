#pragma once
// Shared by the data-set tests: a scratch data set folder with one experiment, builders of
// manifest and CSV text, and the check that loading fails with a message naming the place.
#include "common/error.h"
#include "ident/dataset.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace QTest {
template <> inline char* toString(const std::string& s) {
    return qstrdup(s.c_str());
}
} // namespace QTest

namespace gs::dataset_test {

using namespace gs::ident;

// The backlash example ships in resources/; the baseline example exists only in ../shared.
inline const std::string kBaseline = GS_SHARED_DIR "/data/baseline-example";
inline const std::string kBacklash = GS_EXAMPLES_DIR "/backlash-example";

inline std::string refHeader() {
    std::string s = "t";
    for (int j = 0; j < 18; ++j)
        s += "," + refColumnName(j);
    return s;
}

inline std::string zeros18() {
    std::string s;
    for (int j = 0; j < 18; ++j)
        s += ",0";
    return s;
}

/// Header t, ref1_1..ref6_3, foot1_x, foot1_y, foot1_z.
inline const std::string kHeader = refHeader() + ",foot1_x,foot1_y,foot1_z";

inline std::string row(const std::string& t, const std::string& foot = "0.17,0.09,-0.0456") {
    return t + zeros18() + "," + foot;
}

inline std::string lines(const std::vector<std::string>& ls) {
    std::string s;
    for (const auto& l : ls)
        s += l + "\n";
    return s;
}

inline std::string experimentJson(const std::string& body) {
    return "{" + body + "}";
}

inline const std::string kGoodExperiment =
    R"("id": "exp1", "title": "step", "file": "exp1.csv", "setup": "stand",
       "score": "trajectory", "channels": ["foot1_x", "foot1_y", "foot1_z"], "weight": 1)";

inline std::string
datasetJson(const std::string& experiments,
            const std::string& head = R"("format": "gait-measurements", "version": 1)") {
    return "{" + head + R"(, "robot": "ragno-v1", "experiments": [)" + experiments + "]}";
}

/// A scratch data set folder with dataset.json and exp1.csv, both replaceable per test.
class Scratch {
public:
    Scratch() { QVERIFY(dir_.isValid()); }
    std::string folder() const { return dir_.path().toStdString(); }
    std::string path(const std::string& name) const { return folder() + "/" + name; }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream out(path(name), std::ios::binary);
        out << text;
    }
    /// A valid one-experiment set; the tests then break one thing.
    void good(const std::string& csv = lines({"# exp1", kHeader, row("0"), row("0.01"),
                                              row("0.02")})) const {
        write("dataset.json", datasetJson(experimentJson(kGoodExperiment)));
        write("exp1.csv", csv);
    }
    void json(const std::string& text) const { write("dataset.json", text); }
    void csv(const std::string& text) const { write("exp1.csv", text); }

private:
    QTemporaryDir dir_;
};

/// Loading must throw gs::InputError whose message contains every fragment.
inline bool failsWith(const std::string& folder, const std::vector<std::string>& fragments,
                      std::string* messageOut = nullptr) {
    try {
        loadDataset(folder);
    } catch (const gs::InputError& e) {
        const std::string message = e.what();
        if (messageOut)
            *messageOut = message;
        for (const auto& f : fragments) {
            if (message.find(f) == std::string::npos) {
                qWarning("message \"%s\" lacks \"%s\"", message.c_str(), f.c_str());
                return false;
            }
        }
        return true;
    } catch (const std::exception& e) {
        qWarning("unexpected exception type: %s", e.what());
        return false;
    }
    qWarning("no error thrown");
    return false;
}

#define EXPECT_LOAD_ERROR(folder, ...)                                                             \
    QVERIFY2(failsWith((folder), {__VA_ARGS__}), "wrong or missing InputError")

inline std::string withoutComments(const std::string& text) {
    std::string out;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t nl = text.find('\n', pos);
        const std::string line = text.substr(pos, nl == std::string::npos ? nl : nl - pos + 1);
        if (line.empty() || line[0] != '#')
            out += line;
        pos = nl == std::string::npos ? text.size() : nl + 1;
    }
    return out;
}

inline bool sameValue(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

} // namespace gs::dataset_test
