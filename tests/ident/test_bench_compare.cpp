// Replay and comparison of bench experiments (ident/bench_compare.h): a data set made by the
// model itself scores zero, a different model does not, torque off lets the mass fall; and on
// the shared STS3215 logs the data authors' published M1 and M6 give their reported error.
#include "common/error.h"
#include "ident/bench_compare.h"
#include "ident/bench_identify.h"
#include "ident/bench_log.h"

#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace gs;
using namespace gs::ident;
namespace fs = std::filesystem;

namespace {

/// A bench log whose "measured" angle is the model's own replay (a step up, hold, torque off).
Experiment selfMade(const sim::BenchModel& model, const std::string& id) {
    BenchLog log;
    log.file = id + ".json";
    log.mass_kg = 0.535;
    log.length_m = 0.1;
    log.kp = 16;
    log.vin_v = 15;
    log.trajectory = "lift_and_drop";
    for (int i = 0; i < 400; ++i)
        log.entries.push_back({0.005 * i, 0.0, i < 20 ? 0.0 : 1.2, i < 250, 0.0, 0.0, 12.0, 37.0});
    Experiment e = benchExperiment(log, id);
    const BenchReplay r = replayBench(model, e);
    e.table.measured["q1_1"] = r.simulated_deg;
    return e;
}

} // namespace

class TestBenchCompare : public QObject {
    Q_OBJECT

private slots:
    void aModelReproducesItsOwnData() {
        const sim::BenchModel model = sim::loadDefaultBenchModel();
        Dataset d;
        d.experiments.push_back(selfMade(model, "own"));
        QVERIFY(isBenchDataset(d));
        const BenchComparison same = compareBench(model, d, 1);
        QCOMPARE(same.experiments.size(), size_t(1));
        QCOMPARE(same.samples, size_t(400));
        QVERIFY2(same.angleMae_rad < 1e-12, std::to_string(same.angleMae_rad).c_str());
        // the step lifted the mass, and after torque off it fell back towards 0
        const BenchReplay r = replayBench(model, d.experiments[0]);
        QVERIFY(r.simulated_deg[240] > 40);
        QVERIFY(std::abs(r.simulated_deg[399]) < r.simulated_deg[240] / 2);
        // a weaker motor does not reproduce it
        sim::BenchModel weaker = model;
        weaker.motor.kt_nm_per_a *= 0.7;
        const BenchComparison other = compareBench(weaker, d, 1);
        QVERIFY2(other.angleMae_rad > 0.01, std::to_string(other.angleMae_rad).c_str());
        // the measured supply instead of the nominal one changes the answer too
        sim::BenchModel measured = model;
        measured.supply = sim::BenchSupply::Measured;
        QVERIFY(compareBench(measured, d, 1).angleMae_rad > 0.005);
    }

    void commandDelayShiftsTheResponse() {
        auto step = [](int at) {
            BenchLog log;
            log.file = "s.json";
            log.mass_kg = 1.1682;
            log.length_m = 0.15;
            log.kp = 32;
            log.vin_v = 15;
            for (int i = 0; i < 200; ++i)
                log.entries.push_back({0.005 * i, 0.0, i < at ? 0.0 : 0.9, true, 0, 0, 12, 37});
            return benchExperiment(log, "s");
        };
        sim::BenchModel now = sim::loadDefaultBenchModel();
        sim::BenchModel late = now;
        late.commandDelay_s = 0.025; // five samples
        const BenchReplay delayed = replayBench(late, step(20));
        const BenchReplay shifted = replayBench(now, step(25));
        QCOMPARE(delayed.simulated_deg.size(), shifted.simulated_deg.size());
        for (size_t i = 0; i < delayed.simulated_deg.size(); ++i)
            QVERIFY2(std::abs(delayed.simulated_deg[i] - shifted.simulated_deg[i]) < 1e-9,
                     std::to_string(i).c_str());
        QVERIFY(std::abs(replayBench(now, step(20)).simulated_deg[24] - delayed.simulated_deg[24]) >
                0.01);
        // the bench file holds it
        const sim::BenchModel back = sim::parseBenchModel(sim::benchModelToJson(late), "x.json");
        QCOMPARE(back.commandDelay_s, 0.025);
    }

    void goalRateLimitTurnsAStepIntoARamp() {
        const double v = 5.215, dt = 0.005;
        auto make = [&](bool ramp) {
            BenchLog log;
            log.file = "r.json";
            log.mass_kg = 0.535;
            log.length_m = 0.1;
            log.kp = 32;
            log.vin_v = 15;
            for (int i = 0; i < 120; ++i) {
                double goal = i < 20 ? 0.0 : 0.5;
                if (ramp && i >= 20)
                    goal = std::min(0.5, v * dt * (i - 19));
                log.entries.push_back({dt * i, 0.0, goal, true, 0, 0, 12, 37});
            }
            return benchExperiment(log, "r");
        };
        sim::BenchModel plain = sim::loadDefaultBenchModel();
        sim::BenchModel limited = plain;
        limited.goalRateLimit_rad_s = v;
        const BenchReplay a = replayBench(limited, make(false));
        const BenchReplay b = replayBench(plain, make(true));
        for (size_t i = 0; i < a.simulated_deg.size(); ++i)
            QVERIFY2(std::abs(a.simulated_deg[i] - b.simulated_deg[i]) < 1e-9,
                     std::to_string(i).c_str());
        QVERIFY(std::abs(replayBench(plain, make(false)).simulated_deg[30] - a.simulated_deg[30]) >
                0.1);
        QCOMPARE(sim::parseBenchModel(sim::benchModelToJson(limited), "x.json").goalRateLimit_rad_s,
                 v);
    }

    // Data made by a known servo (kt 3.0, Coulomb 0.09 N m): the fit recovers both from the
    // bundled start (kt 3.607, 0.05283) and the held-out kp 32 experiment improves too.
    void identifyRecoversAKnownServo() {
        sim::BenchModel truth = sim::loadDefaultBenchModel();
        truth.motor.kt_nm_per_a = 3.0;
        sim::benchEffectSettings(truth, "coulomb_viscous").values[0] = 0.09;
        Dataset d;
        d.folder = "synthetic";
        int n = 0;
        for (double kp : {8.0, 16.0, 32.0}) {
            BenchLog log;
            log.file = "k.json";
            log.mass_kg = 1.1682;
            log.length_m = 0.15;
            log.kp = kp;
            log.vin_v = 15;
            for (int i = 0; i < 300; ++i)
                log.entries.push_back(
                    {0.005 * i, 0.0, 1.0 * std::sin(0.004 * i * i), i < 260, 0, 0, 12, 37});
            Experiment e = benchExperiment(log, "k" + std::to_string(n++));
            e.table.measured["q1_1"] = replayBench(truth, e).simulated_deg;
            d.experiments.push_back(e);
        }
        BenchFitOptions o;
        o.parameters = {"kt", "friction_base"};
        o.maxEvaluations = 120;
        o.threads = 1;
        const BenchFitResult r = identifyBench(sim::loadDefaultBenchModel(), d, o);
        QCOMPARE(r.fitIds.size(), size_t(2));
        QCOMPARE(r.heldOutIds, std::vector<std::string>{"k2"});
        QVERIFY2(std::abs(r.model.motor.kt_nm_per_a / 3.0 - 1) < 0.02,
                 std::to_string(r.model.motor.kt_nm_per_a).c_str());
        sim::BenchModel fitted = r.model;
        const double base = sim::benchEffectSettings(fitted, "coulomb_viscous").values[0];
        QVERIFY2(std::abs(base / 0.09 - 1) < 0.1, std::to_string(base).c_str());
        QVERIFY(r.fitAfter_rad < 0.2 * r.fitBefore_rad);
        QVERIFY(r.heldOutAfter_rad < 0.2 * r.heldOutBefore_rad);
        o.parameters = {"kv"};
        QVERIFY_THROWS_EXCEPTION(InputError, identifyBench(sim::loadDefaultBenchModel(), d, o));
    }

    void notABenchExperiment() {
        Experiment e = selfMade(sim::loadDefaultBenchModel(), "x");
        e.setup = Setup::Stand;
        QVERIFY_THROWS_EXCEPTION(InputError, replayBench(sim::loadDefaultBenchModel(), e));
        Dataset d;
        d.experiments.push_back(e);
        QVERIFY(!isBenchDataset(d));
    }

    // The published fits on the 60 shared logs (test_*_shared, registered only where ../shared
    // exists). The data README: M1 0.0323 and M6 0.0309 on the authors' cleaned subset, M6 0.0415
    // on all data.
    void publishedFitsOnTheSharedLogs() {
        const fs::path bench = fs::path(GS_SHARED_DIR) / "data" / "sts3215-bench";
        std::vector<std::string> paths;
        for (const auto& f : fs::directory_iterator(bench / "logs"))
            paths.push_back(f.path().string());
        std::sort(paths.begin(), paths.end());
        QCOMPARE(paths.size(), size_t(60));
        const Dataset d = importBenchLogs(paths);
        const sim::BenchModel m1 = sim::loadDefaultBenchModel();
        const sim::BenchModel m6 =
            sim::loadBenchModel(std::string(GS_SOURCE_DIR) + "/resources/examples/bench/"
                                                             "sts3215-m6-published.json");
        const BenchComparison c1 = compareBench(m1, d);
        const BenchComparison c6 = compareBench(m6, d);
        qInfo("M1 published: %.4f rad, M6 published: %.4f rad (all 60 logs)", c1.angleMae_rad,
              c6.angleMae_rad);
        for (const auto& x : c6.experiments)
            QVERIFY2(!x.blewUp, x.id.c_str());
        // M6 on all data within 25 % of the authors' 0.0415, and better than M1
        QVERIFY2(std::abs(c6.angleMae_rad / 0.0415 - 1) < 0.25,
                 std::to_string(c6.angleMae_rad).c_str());
        QVERIFY(c6.angleMae_rad < c1.angleMae_rad);
    }
};

QTEST_APPLESS_MAIN(TestBenchCompare)
#include "test_bench_compare.moc"
