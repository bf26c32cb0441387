// The Evolution dock's cross-engine report: a short evolution ends, and the dock and the log
// show the best gait's speed on the engine it evolved on and walked again on the other, with
// their ratio, and the warning when they are more than 15 % apart. The expected figures are
// walked here again with core's GaitEvaluator on both engines.
#include "evaluation/cross_engine.h"
#include "evaluation/gait_evaluator.h"
#include "evolution_dock.h"
#include "project_document.h"
#include "sim/engine.h"
#include "widget_test_util.h"
#include "widgets/evolution/evolution_runner.h"

#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace gs;

namespace {

struct Expected {
    double own_mps = 0, other_mps = 0;
    bool flagged = false;
};

// The best gait of `o` walked again on both engines, as a person would check it by hand.
Expected walkOnBoth(const widgets::ExperimentPlan& plan, const widgets::RunOutcome& o) {
    sim::SimModel own = plan.runModel();
    sim::SimModel other = own;
    other.engine = own.engine == sim::Engine::Ode ? sim::Engine::Mujoco : sim::Engine::Ode;
    Expected e;
    e.own_mps = evaluation::GaitEvaluator(own).evaluate(o.result.best, plan.cycleTime_s).speed_mps;
    e.other_mps =
        evaluation::GaitEvaluator(other).evaluate(o.result.best, plan.cycleTime_s).speed_mps;
    e.flagged = std::abs(e.other_mps - e.own_mps) / std::max(std::abs(e.own_mps), 1e-3) >
                evaluation::kCrossEngineTolerance;
    return e;
}

} // namespace

class TestCrossEngineDock : public QObject {
    Q_OBJECT

    struct Run {
        widgets::ExperimentPlan plan;
        widgets::RunOutcome best;
        QStringList log;
        QString line;
        bool iconShown = false;
    };

    // Runs `plan` through the dock's runner, as the wizard does, and reads what the dock shows.
    static Run runThroughDock(widgets::ExperimentPlan plan) {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        studio::ProjectDocument document(&settings, dir.path());
        studio::EvolutionDock dock(&document);
        dock.resize(900, 400);
        dock.show();
        Run r;
        connect(&dock, &studio::EvolutionDock::message, &dock,
                [&r](const QString& m) { r.log << m; });
        QSignalSpy finished(dock.runner(), &widgets::EvolutionRunner::finished);
        if (!dock.runner()->start(plan))
            return r;
        if (!finished.wait(60000))
            return r;
        r.plan = plan;
        for (const widgets::RunOutcome& o : dock.runner()->outcomes())
            if (o.error.isEmpty() &&
                (r.best.label.isEmpty() ||
                 o.result.bestFitness.fitness > r.best.result.bestFitness.fitness))
                r.best = o;
        r.line = dock.crossEngineLine()->isVisible() ? dock.crossEngineLine()->text() : QString();
        r.iconShown = dock.crossEngineWarning()->isVisible();
        return r;
    }

    static widgets::ExperimentPlan tinyPlan(const std::string& stage, uint64_t seed) {
        widgets::ExperimentPlan plan;
        plan.model = sim::defaultModel();
        plan.stage = stage;
        plan.firstSeed = seed;
        plan.runs = 1;
        plan.maxPopulation = 6;
        plan.maxEvaluations = 12;
        plan.cycleTime_s = 0.8;
        return plan;
    }

    // What the dock and the log must say for `r`, from the figures walked again here.
    static void checkShown(const Run& r, bool expectFlag) {
        QVERIFY2(!r.best.label.isEmpty(), "the run did not finish");
        QVERIFY(!r.line.isEmpty());
        const Expected e = walkOnBoth(r.plan, r.best);
        qInfo("%s", qPrintable(r.line));
        QCOMPARE(r.best.result.bestFitness.speed_mps, e.own_mps); // the evolution's own figure
        QCOMPARE(e.flagged, expectFlag); // the case is the one this test is about
        const QString own = QString::number(e.own_mps, 'f', 3);
        const QString other = QString::number(e.other_mps, 'f', 3);
        const QString ratio = QString::number(e.other_mps / e.own_mps, 'f', 2);
        for (const QString& shown : {r.line, r.log.join("\n")}) {
            QVERIFY2(shown.contains(own + " m/s on ODE"), qPrintable(shown));
            QVERIFY2(shown.contains(other + " m/s re-simulated on MuJoCo"), qPrintable(shown));
            QVERIFY2(shown.contains("ratio " + ratio), qPrintable(shown));
            QCOMPARE(shown.contains("engine artefact"), e.flagged);
        }
        QCOMPARE(r.iconShown, e.flagged);
        QCOMPARE(r.log.filter("warning:").size(), e.flagged ? 1 : 0);
    }

private slots:
    void engineMissingIsSaid() {
        if (sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("this build has MuJoCo; the other cases show its speeds");
        const Run r = runThroughDock(tinyPlan("6", 1));
        QVERIFY(r.line.contains("MuJoCo: other engine not available"));
        QVERIFY(!r.iconShown);
    }

    // A stage-1 gait (no rules: legs stumble and drag) whose speed hangs on the contact model.
    void enginesDisagree() {
        if (!sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("this build has no MuJoCo engine");
        checkShown(runThroughDock(tinyPlan(kDisagreeStage, kDisagreeSeed)), true);
    }

    // A stage-6 tripod started from the hand tripod, over the paper's Ts = 1.6 s: both
    // engines walk it alike.
    void enginesAgree() {
        if (!sim::engineAvailable(sim::Engine::Mujoco))
            QSKIP("this build has no MuJoCo engine");
        widgets::ExperimentPlan plan = tinyPlan("6", 1);
        plan.cycleTime_s = 1.6;
        plan.seedGaits = {test::handTripod()};
        checkShown(runThroughDock(plan), false);
    }

private:
    static constexpr const char* kDisagreeStage = "1";
    static constexpr uint64_t kDisagreeSeed = 1;
};

QTEST_MAIN(TestCrossEngineDock)
#include "test_cross_engine_dock.moc"
