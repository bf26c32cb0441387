// Pendulum-bench logs (bam's JSON layout) into the measurement format, setup `bench`
// (docs/bench-setup.md): a round trip keeps every value the format can hold exactly, bad logs
// are refused with a message naming file, key and value, and all shared logs import.
#include "common/atomic_file.h"
#include "common/error.h"
#include "ident/bench_log.h"
#include "ident/dataset.h"
#include "ident/dataset_text.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace gs::ident;
namespace fs = std::filesystem;

namespace {

/// A small synthetic log: a step of the goal, torque switched off for the last third, values
/// that are awkward in decimal (0.1-step timestamps as Python sums them, 2*pi/4096 counts).
nlohmann::json syntheticLog(int n = 30) {
    nlohmann::json log = {{"mass", 0.535}, {"length", 0.1},        {"kp", 8},
                          {"vin", 15.0},   {"trajectory", "step"}, {"sample_rate", 100.0},
                          {"dt", 0.005},   {"motor", "sts3215"},   {"offset", 0.0}};
    nlohmann::json entries = nlohmann::json::array();
    double t = 0;
    for (int i = 0; i < n; ++i) {
        const double count = 2 * M_PI / 4096;
        entries.push_back({{"timestamp", t},
                           {"position", count * (i * 7 % 40 - 10)},
                           {"goal_position", i < 5 ? 0.0 : 0.7853981633974483},
                           {"torque_enable", i < 2 * n / 3},
                           {"speed", 0.1 * i - 1.3},
                           {"current", 133.63999938964844 + i},
                           {"input_volts", 11.9 + 0.1 * (i % 3)},
                           {"temp", 37.0 + (i > 20)},
                           {"load", 0.0},
                           {"torque", 10.489999771118164}});
        t += 0.005; // 0.0050000000000001155 etc., as the shared logs hold them
    }
    log["entries"] = entries;
    return log;
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// Every value of `log` is in `x` as the format holds it: t to 1 us, angles in degrees by the
/// import's conversion, current in A, the rest unchanged, the conditions in `bench`.
void expectSameAsLog(const BenchLog& log, const Experiment& x) {
    QCOMPARE(x.setup, Setup::Bench);
    QVERIFY(x.bench.has_value());
    QCOMPARE(x.bench->mass_kg, log.mass_kg);
    QCOMPARE(x.bench->length_m, log.length_m);
    QCOMPARE(x.bench->kp, log.kp);
    QCOMPARE(x.bench->vin_v, log.vin_v);
    QCOMPARE(x.bench->trajectory, log.trajectory);
    QCOMPARE(x.bench->source, fs::path(log.file).filename().string());
    QCOMPARE(x.channels, std::vector<std::string>{"q1_1"});
    const ExperimentTable& t = x.table;
    QCOMPARE(t.rows(), log.entries.size());
    for (const auto& name :
         {"q1_1", kBenchTorqueEnable, kBenchSpeed, kBenchCurrent, kBenchVolts, kBenchTemp})
        QVERIFY2(t.has(name), name);
    const double t0 = log.entries.front().timestamp_s;
    for (size_t i = 0; i < t.rows(); ++i) {
        const BenchLog::Entry& e = log.entries[i];
        const std::string at = "row " + std::to_string(i);
        QVERIFY2(t.t_s[i] == detail::roundedTime(e.timestamp_s - t0), at.c_str());
        QVERIFY2(std::abs(t.t_s[i] - (e.timestamp_s - t0)) <= 5e-7, at.c_str());
        QVERIFY2(t.refs_deg[i][0] == benchDegrees(e.goal_rad), at.c_str());
        for (size_t j = 1; j < t.refs_deg[i].size(); ++j)
            QVERIFY2(t.refs_deg[i][j] == 0.0, at.c_str());
        QVERIFY2(t.column("q1_1")[i] == benchDegrees(e.position_rad), at.c_str());
        // Back to the log's radians: equal to the last bit or the next double.
        const double back = t.column("q1_1")[i] * (M_PI / 180.0);
        QVERIFY2(std::abs(back - e.position_rad) <= 2e-16 * std::max(1.0, std::abs(back)),
                 at.c_str());
        QVERIFY2(t.column(kBenchTorqueEnable)[i] == (e.torqueEnable ? 1.0 : 0.0), at.c_str());
        QVERIFY2(t.column(kBenchSpeed)[i] == benchDegrees(e.speed_rad_s), at.c_str());
        QVERIFY2(t.column(kBenchCurrent)[i] == e.current_ma / 1000.0, at.c_str());
        QVERIFY2(t.column(kBenchVolts)[i] == e.inputVolts_v, at.c_str());
        QVERIFY2(t.column(kBenchTemp)[i] == e.temp_c, at.c_str());
    }
}

void expectLogError(const std::string& text, const std::vector<std::string>& mustName) {
    try {
        parseBenchLog(text, "bad.json");
        QFAIL(("accepted: " + text.substr(0, 200)).c_str());
    } catch (const gs::InputError& e) {
        const std::string msg = e.what();
        QVERIFY2(msg.find('\n') == std::string::npos, msg.c_str());
        QVERIFY2(msg.rfind("bad.json: ", 0) == 0, msg.c_str());
        for (const auto& s : mustName)
            QVERIFY2(msg.find(s) != std::string::npos, (msg + "  (expected: " + s + ")").c_str());
    }
}

} // namespace

class TestBenchLog : public QObject {
    Q_OBJECT

private slots:
    void readsTheLogLayout() {
        const BenchLog log = parseBenchLog(syntheticLog().dump(), "syn.json");
        QCOMPARE(log.entries.size(), size_t(30));
        QCOMPARE(log.mass_kg, 0.535);
        QCOMPARE(log.kp, 8.0);
        QCOMPARE(log.vin_v, 15.0);
        QCOMPARE(log.trajectory, std::string("step"));
        QCOMPARE(log.entries[5].goal_rad, 0.7853981633974483);
        QVERIFY(log.entries[19].torqueEnable);
        QVERIFY(!log.entries[20].torqueEnable);
    }

    void roundTripKeepsEveryValue() {
        QTemporaryDir dir;
        const std::string logPath = dir.filePath("sysid_step.json").toStdString();
        writeText(logPath, syntheticLog().dump());
        const Dataset made = importBenchLogs({logPath});
        QCOMPARE(made.robot, std::string("sts3215-bench"));
        QCOMPARE(made.experiments.size(), size_t(1));
        QCOMPARE(made.experiments[0].id, std::string("sysid_step"));
        const std::string out = dir.filePath("ds").toStdString();
        saveDataset(made, out);
        const Dataset back = loadDataset(out);
        QVERIFY2(back.warnings.empty(), back.warnings.empty() ? "" : back.warnings[0].c_str());
        QCOMPARE(back.experiments.size(), size_t(1));
        expectSameAsLog(readBenchLog(logPath), back.experiments[0]);
        // And once more: saving what was read writes the same files.
        const std::string again = dir.filePath("ds2").toStdString();
        saveDataset(back, again);
        QCOMPARE(gs::readWholeFile(again + "/sysid_step.csv"),
                 gs::readWholeFile(out + "/sysid_step.csv"));
        QCOMPARE(gs::readWholeFile(again + "/dataset.json"),
                 gs::readWholeFile(out + "/dataset.json"));
    }

    void idsAreUniqueAndFileSafe() {
        QTemporaryDir dir;
        const std::string a = dir.filePath("a b.json").toStdString();
        fs::create_directories(dir.filePath("sub").toStdString());
        const std::string b = dir.filePath("sub/a b.json").toStdString();
        writeText(a, syntheticLog(5).dump());
        writeText(b, syntheticLog(6).dump());
        const Dataset d = importBenchLogs({a, b});
        QCOMPARE(d.experiments[0].id, std::string("a_b"));
        QCOMPARE(d.experiments[1].id, std::string("a_b_2"));
        saveDataset(d, dir.filePath("ds").toStdString());
        QCOMPARE(loadDataset(dir.filePath("ds").toStdString()).experiments[1].table.rows(),
                 size_t(6));
    }

    void malformedLogsNameFileKeyAndValue() {
        nlohmann::json j = syntheticLog(8);
        j.erase("kp");
        expectLogError(j.dump(), {"kp", "missing required key"});

        j = syntheticLog(8);
        j["entries"][3].erase("goal_position");
        expectLogError(j.dump(), {"entries[3].goal_position", "missing required key"});

        j = syntheticLog(8);
        j["entries"][4]["timestamp"] = 0.01; // entries[3] is at 0.015
        expectLogError(j.dump(), {"entries[4].timestamp", "strictly increasing", "0.01",
                                  "entries[3].timestamp"});

        j = syntheticLog(8);
        j["entries"][2]["timestamp"] = j["entries"][1]["timestamp"];
        expectLogError(j.dump(), {"entries[2].timestamp", "strictly increasing"});

        j = syntheticLog(8);
        j["entries"][6]["position"] = "0.5";
        expectLogError(j.dump(), {"entries[6].position", "expected a number", "\"0.5\""});

        j = syntheticLog(8);
        j["entries"][1]["torque_enable"] = 1;
        expectLogError(j.dump(), {"entries[1].torque_enable", "true or false", "(value 1)"});

        j = syntheticLog(8);
        j["entries"][5]["current"] = nullptr;
        expectLogError(j.dump(), {"entries[5].current", "expected a number", "null"});

        j = syntheticLog(8);
        j["mass"] = -0.5;
        expectLogError(j.dump(), {"mass", "must be positive", "-0.5"});

        j = syntheticLog(8);
        j["entries"] = nlohmann::json::array();
        expectLogError(j.dump(), {"entries", "no entries"});

        j = syntheticLog(8);
        j["entries"][2] = 7;
        expectLogError(j.dump(), {"entries[2]", "expected an object", "7"});

        expectLogError("[1, 2]", {"expected a JSON object"});
        expectLogError("{\"mass\": ", {"not valid JSON"});
        expectLogError("{\"mass\": 1e400}", {"not valid JSON", "1e400"}); // beyond double
    }

    void nanTokensAreNamed() {
        // Python's json.dump writes NaN and Infinity as bare tokens (not JSON).
        nlohmann::json j = syntheticLog(8);
        j["entries"][4]["speed"] = 12345.5;
        std::string text = j.dump();
        text.replace(text.find("12345.5"), 7, "NaN");
        expectLogError(text, {"entries[4].speed", "not a finite number", "(value NaN)"});
        j = syntheticLog(8);
        j["vin"] = 12345.5;
        text = j.dump();
        text.replace(text.find("12345.5"), 7, "-Infinity");
        expectLogError(text, {"vin", "not a finite number", "-Infinity"});
        // A string that merely contains NaN stays a string.
        j = syntheticLog(8);
        j["trajectory"] = "NaN Infinity";
        QCOMPARE(parseBenchLog(j.dump(), "ok.json").trajectory, std::string("NaN Infinity"));
    }

    void benchEntryNeedsItsConditions() {
        QTemporaryDir dir;
        const std::string logPath = dir.filePath("l.json").toStdString();
        writeText(logPath, syntheticLog(5).dump());
        const std::string out = dir.filePath("ds").toStdString();
        saveDataset(importBenchLogs({logPath}), out);
        nlohmann::json manifest = nlohmann::json::parse(gs::readWholeFile(out + "/dataset.json"));
        QVERIFY(manifest["experiments"][0]["setup"] == "bench");
        QVERIFY(manifest["experiments"][0]["bench"]["kp"] == 8);
        manifest["experiments"][0]["bench"].erase("length_m");
        writeText(out + "/dataset.json", manifest.dump());
        try {
            loadDataset(out);
            QFAIL("a bench entry without length_m was accepted");
        } catch (const gs::InputError& e) {
            QVERIFY2(std::string(e.what()).find("experiments[0].bench.length_m") !=
                         std::string::npos,
                     e.what());
        }
        manifest["experiments"][0].erase("bench");
        writeText(out + "/dataset.json", manifest.dump());
        QVERIFY_THROWS_EXCEPTION(gs::InputError, loadDataset(out));

        Experiment x = importBenchLogs({logPath}).experiments[0];
        x.bench.reset();
        Dataset d;
        d.robot = "sts3215-bench";
        d.experiments.push_back(x);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 saveDataset(d, dir.filePath("ds3").toStdString()));
    }

    // All 60 shared logs import and read back exactly (test_*_shared, registered only where
    // ../shared exists).
    void allSharedLogsImport() {
        const fs::path bench = fs::path(GS_SHARED_DIR) / "data" / "sts3215-bench";
        std::ifstream index(bench / "index.csv");
        std::string line;
        std::getline(index, line); // header
        std::vector<std::string> paths;
        std::vector<size_t> samples;
        while (std::getline(index, line)) {
            std::stringstream ss(line);
            std::string cell;
            std::vector<std::string> cells;
            while (std::getline(ss, cell, ','))
                cells.push_back(cell);
            QCOMPARE(cells.size(), size_t(7));
            paths.push_back((bench / "logs" / cells[0]).string());
            samples.push_back(std::stoul(cells[5]));
        }
        QCOMPARE(paths.size(), size_t(60));
        QTemporaryDir dir;
        const std::string out = dir.filePath("bench").toStdString();
        saveDataset(importBenchLogs(paths), out);
        const Dataset back = loadDataset(out);
        QVERIFY2(back.warnings.empty(), back.warnings.empty() ? "" : back.warnings[0].c_str());
        QCOMPARE(back.experiments.size(), size_t(60));
        for (size_t i = 0; i < paths.size(); ++i) {
            QCOMPARE(back.experiments[i].table.rows(), samples[i]);
            expectSameAsLog(readBenchLog(paths[i]), back.experiments[i]);
        }
    }
};

QTEST_APPLESS_MAIN(TestBenchLog)
#include "test_bench_log.moc"
