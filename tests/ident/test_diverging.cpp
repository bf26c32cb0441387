// Numbers that must not lie. A stand leg that diverges (its trunk is kinematic, so the trunk
// check alone never sees it) is a failed replay with a large error in compare, identify and
// diagnose, never a perfect fit; NaN in the measurement is a sample skipped and counted, kept
// apart from NaN in the simulation. A model that makes ODE fail one of its checks (dError /
// dDebug, which abort the process by default) fails one replay instead of ending the process.
#include "../common/engine_under_test.h"
#include "ident/compare.h"
#include "ident/diagnose.h"
#include "ident/identify.h"
#include "ident/synthesize.h"
#include "sim/engine.h"
#include "sim/model.h"
#include "sim/simulator.h"

#include <QtTest>
#include <cmath>
#include <limits>

using namespace gs;

namespace {

/// The stand experiments exp1 and exp2 (leg 1) from the default model, lightly noisy, and the
/// floor gait ver1 held out (weight 0).
const ident::Dataset& standData() {
    static const ident::Dataset data = [] {
        ident::SynthesizeOptions o;
        o.only = {"exp1", "exp2", "ver1"};
        o.seed = 5;
        o.threads = 2;
        return ident::synthesizeDataset(test::modelUnderTest(), o);
    }();
    return data;
}

/// A model whose stand legs diverge: an over-relaxed constraint solver (ERP 40: every joint
/// error is "corrected" forty times over each step), which no identified parameter touches.
sim::SimModel divergingModel() {
    sim::SimModel m = sim::defaultModel();
    m.solver.erp = 40;
    return m;
}

} // namespace

class TestDiverging : public QObject {
    Q_OBJECT
private slots:
    void standLegDivergenceIsCaught() {
        sim::Simulator s(divergingModel(), sim::Setup::Stand, 0.0,
                         {true, false, false, false, false, false});
        robot::JointArray refs{};
        refs[0] = -45;
        s.setReferences(refs);
        for (int i = 0; i < 2000 && !s.blewUp(); ++i)
            s.step();
        QVERIFY2(s.blewUp(), "a diverging stand leg must be flagged");
    }

    void compareGivesALargeError() {
        ident::CompareOptions o;
        o.threads = 2;
        o.only = {"exp1", "exp2"};
        const ident::ComparisonResult r = ident::compareModel(divergingModel(), standData(), o);
        QCOMPARE(r.experiments.size(), size_t(2));
        for (const auto& e : r.experiments) {
            qInfo("%s: error %g, diverged %d", e.id.c_str(), e.error, int(e.blewUp));
            QVERIFY(e.blewUp);
            QCOMPARE(e.error, ident::kBlowUpError);
        }
        QVERIFY(r.totalError >= ident::kBlowUpError);
        QVERIFY(!r.warnings.empty());
        // The model that made the data, for contrast: small and not diverged.
        const ident::ComparisonResult good =
            ident::compareModel(sim::defaultModel(), standData(), o);
        for (const auto& e : good.experiments)
            QVERIFY(!e.blewUp && e.error < 0.1 * ident::kBlowUpError);
    }

    void identifyGivesALargeError() {
        ident::IdentifyOptions o;
        o.parameters = {"k"};
        o.experiments = {"exp1", "exp2"};
        o.maxEvaluations = 4;
        o.refineIterations = 1;
        o.staged = false;
        o.threads = 2;
        const ident::IdentifyResult r = ident::identify(divergingModel(), standData(), o);
        qInfo("identify on a diverging model: error before %g, after %g", r.errorBefore,
              r.errorAfter);
        QVERIFY(r.errorBefore >= ident::kBlowUpError);
        QVERIFY(r.errorAfter >= ident::kBlowUpError);
    }

    void diagnoseGivesALargeError() {
        ident::DiagnoseOptions o;
        o.threads = 2;
        o.refineIterations = 1;
        o.candidates = {"backlash"};
        const ident::DiagnoseResult r = ident::diagnose(divergingModel(), standData(), o);
        qInfo("diagnose on a diverging model: base error %g, held out %g, verdict %s", r.baseError,
              r.baseHeldout, r.verdict.c_str());
        QVERIFY(r.baseError >= ident::kBlowUpError);
        for (const auto& c : r.ranking)
            QVERIFY2(c.errorAfter >= ident::kBlowUpError, c.effect.c_str());
    }

    void nanInTheMeasurementIsSkippedAndCounted() {
        ident::Dataset data = standData();
        ident::Experiment& x = data.experiments.front();
        auto& col = x.table.measured.at(x.channels.front());
        const size_t n = col.size();
        for (size_t i = 10; i < 20; ++i)
            col[i] = std::numeric_limits<double>::quiet_NaN();
        ident::CompareOptions o;
        o.threads = 2;
        o.only = {x.id};
        const ident::ComparisonResult r = ident::compareModel(test::modelUnderTest(), data, o);
        const ident::ExperimentScore& s = r.experiments.front();
        QVERIFY(!s.blewUp);
        QVERIFY(s.error < 0.1 * ident::kBlowUpError);
        QCOMPARE(s.skippedSamples, 10 * int(x.channels.size() > 0));
        bool reported = false;
        for (const auto& w : r.warnings)
            reported = reported || w.find("not measured") != std::string::npos;
        QVERIFY2(reported, "skipped samples must be reported");
        QVERIFY(n > 20);
    }

    void nanInTheSimulationIsAFailedReplay() {
        // A replay whose simulated channel holds a NaN where the measurement has a value.
        const ident::Experiment& x = standData().experiments.front();
        ident::ReplaySession session(test::modelUnderTest());
        ident::ExperimentReplay r = session.replay(x);
        QVERIFY(!r.blewUp);
        const ident::ExperimentScore good = ident::scoreExperiment(x, r);
        r.simulated.at(x.channels.front())[5] = std::numeric_limits<double>::quiet_NaN();
        const ident::ExperimentScore bad = ident::scoreExperiment(x, r);
        QVERIFY(bad.blewUp);
        QCOMPARE(bad.error, ident::kBlowUpError);
        QVERIFY(good.error < bad.error);
    }

    // Identify and diagnose give the same result on 1 and 2 threads (small budgets).
    void identifyAndDiagnoseIndependentOfThreads() {
        sim::SimModel start = test::modelUnderTest();
        start.base.servoGain_per_s = 9;
        ident::IdentifyOptions io;
        io.parameters = {"k", "omega_max"};
        io.experiments = {"exp1", "exp2"};
        io.maxEvaluations = 8;
        io.refineIterations = 2;
        io.seed = 3;
        io.threads = 1;
        const ident::IdentifyResult one = ident::identify(start, standData(), io);
        io.threads = 2;
        const ident::IdentifyResult two = ident::identify(start, standData(), io);
        qInfo("identify: error %.9g on 1 thread, %.9g on 2; k %.9g / %.9g", one.errorAfter,
              two.errorAfter, one.parameters.front().value, two.parameters.front().value);
        QCOMPARE(one.errorAfter, two.errorAfter);
        QCOMPARE(one.evaluations, two.evaluations);
        for (size_t i = 0; i < one.parameters.size(); ++i)
            QCOMPARE(one.parameters[i].value, two.parameters[i].value);

        ident::DiagnoseOptions d;
        d.refineIterations = 1;
        for (const char* c : {"backlash", "latency", "deadband"}) // two the engine expresses
            if (d.candidates.size() < 2 && sim::engineCannotExpress(start, c).empty())
                d.candidates.push_back(c);
        d.threads = 1;
        const ident::DiagnoseResult a = ident::diagnose(start, standData(), d);
        d.threads = 2;
        const ident::DiagnoseResult b = ident::diagnose(start, standData(), d);
        qInfo("diagnose: verdict %s / %s, base error %.9g / %.9g", a.verdict.c_str(),
              b.verdict.c_str(), a.baseError, b.baseError);
        QCOMPARE(a.verdict, b.verdict);
        QCOMPARE(a.baseError, b.baseError);
        QCOMPARE(a.baseHeldout, b.baseHeldout);
        QCOMPARE(a.ranking.size(), b.ranking.size());
        for (size_t i = 0; i < a.ranking.size(); ++i) {
            QCOMPARE(a.ranking[i].effect, b.ranking[i].effect);
            QCOMPARE(a.ranking[i].errorAfter, b.ranking[i].errorAfter);
            QCOMPARE(a.ranking[i].heldoutAfter, b.ranking[i].heldoutAfter);
            QCOMPARE(a.ranking[i].values, b.ranking[i].values);
        }
    }

    // A tibia shorter than the floor geometry's tip clearance makes ODE's box check fail
    // (dDebug "Bad argument(s) in dxBox()"), which aborts the process by default.
    void odeErrorFailsOneReplay() {
        sim::SimModel m = sim::defaultModel();
        m.robot.tibia.length_m = 0.015;
        ident::ReplaySession session(m);
        const ident::Experiment* floor = nullptr;
        for (const auto& e : standData().experiments)
            if (e.setup == ident::Setup::Floor)
                floor = &e;
        QVERIFY(floor);
        const ident::ExperimentReplay r = session.replay(*floor);
        QVERIFY(r.blewUp);
        QVERIFY(!r.warnings.empty());
        qInfo("%s", r.warnings.front().c_str());
        QVERIFY2(r.warnings.front().find("ODE") != std::string::npos, r.warnings.front().c_str());
        // The thread goes on simulating: the next replay, with a sound model, works.
        ident::ReplaySession sound(sim::defaultModel());
        const ident::ExperimentReplay ok = sound.replay(*floor);
        QVERIFY(!ok.blewUp);
        QCOMPARE(ok.t_s.size(), floor->table.rows());
        // Scored as a failed replay.
        QCOMPARE(ident::scoreExperiment(*floor, r).error, ident::kBlowUpError);
    }
};

QTEST_APPLESS_MAIN(TestDiverging)
#include "test_diverging.moc"
