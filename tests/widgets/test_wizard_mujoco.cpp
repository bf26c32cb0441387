// "Evolve on MuJoCo, confirm on ODE" in the experiment wizard, clicked through as a person
// would: two tiny stages evolve on MuJoCo, and the results page shows each run's MuJoCo and
// ODE speeds and the flag, and a line per stage. The expected figures are walked again here
// with core's GaitEvaluator on both engines.
#include "evaluation/cross_engine.h"
#include "evaluation/gait_evaluator.h"
#include "evolution_dock.h"
#include "project_document.h"
#include "sim/engine.h"
#include "widget_test_util.h"
#include "widgets/evolution/experiment_wizard.h"
#include "widgets/evolution/wizard_pages.h"

#include <QCheckBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace gs;
using Results = widgets::ResultsPage;
using test::typeInto;

class TestWizardMujoco : public QObject {
    Q_OBJECT

    static void next(widgets::ExperimentWizard* wizard) {
        QTest::mouseClick(wizard->button(QWizard::NextButton), Qt::LeftButton);
    }

    // From the settings page: the runs evolve, the results page opens; checks each row.
    static void runStageAndCheck(widgets::ExperimentWizard* wizard, const QString& stage) {
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::SettingsPageId));
        auto* mujoco = wizard->findChild<QCheckBox*>("mujocoConfirmOde");
        QVERIFY(mujoco->isChecked()); // kept from the first stage
        next(wizard);
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::RunPageId));
        QVERIFY(wizard->findChild<QLabel*>("cliCommand")->text().contains("--engine mujoco"));
        auto* page = qobject_cast<widgets::RunPage*>(wizard->currentPage());
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), 60000);
        next(wizard);
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::ResultsPageId));

        auto* table = wizard->findChild<QTableWidget*>("resultsTable");
        QCOMPARE(table->horizontalHeaderItem(Results::SpeedColumn)->text(),
                 QString("MuJoCo speed (m/s)"));
        QCOMPARE(table->horizontalHeaderItem(Results::OtherSpeedColumn)->text(),
                 QString("ODE speed (m/s)"));
        const widgets::ExperimentPlan& plan = wizard->plan();
        sim::SimModel onMujoco = plan.model;
        onMujoco.engine = sim::Engine::Mujoco;
        sim::SimModel onOde = plan.model;
        onOde.engine = sim::Engine::Ode;
        evaluation::GaitEvaluator mujocoWalk(onMujoco), odeWalk(onOde);
        QCOMPARE(table->rowCount(), int(wizard->outcomes().size()));
        for (int row = 0; row < table->rowCount(); ++row) {
            const widgets::RunOutcome& o = wizard->outcomes()[row];
            QCOMPARE(o.engine, sim::Engine::Mujoco);
            QVERIFY(o.label.contains("on MuJoCo"));
            const double mj = mujocoWalk.evaluate(o.result.best, plan.cycleTime_s).speed_mps;
            const double ode = odeWalk.evaluate(o.result.best, plan.cycleTime_s).speed_mps;
            const bool flagged = std::abs(ode - mj) / std::max(std::abs(mj), 1e-3) >
                                 evaluation::kCrossEngineTolerance;
            QCOMPARE(table->item(row, Results::SpeedColumn)->text(), QString::number(mj, 'f', 3));
            QCOMPARE(table->item(row, Results::OtherSpeedColumn)->text(),
                     QString::number(ode, 'f', 3));
            const QString check = table->item(row, Results::CheckColumn)->text();
            QCOMPARE(check.contains("engine artefact"), flagged);
            QCOMPARE(check.startsWith("ok"), !flagged);
            QCOMPARE(!table->item(row, Results::CheckColumn)->icon().isNull(), flagged);
        }
        // The selected (best) run's line and this stage's line in the stage list.
        const int picked = wizard->pickedRun().value();
        const widgets::RunOutcome& best = wizard->outcomes()[picked];
        const QString line = wizard->findChild<QLabel*>("crossEngine")->text();
        QVERIFY2(line.contains(table->item(picked, Results::OtherSpeedColumn)->text() +
                               " m/s re-simulated on ODE"),
                 qPrintable(line));
        QCOMPARE(line.contains("engine artefact"), best.crossEngine.flagged);
        const QStringList stages = wizard->findChild<QLabel*>("stageChecks")->text().split('\n');
        QVERIFY2(stages.back().contains("Stage " + stage + " best"), qPrintable(stages.back()));
        QVERIFY(stages.back().contains(best.label));
    }

private slots:
    void evolveOnMujocoConfirmOnOde() {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        studio::ProjectDocument document(&settings, dir.path());
        studio::EvolutionDock dock(&document);
        dock.show();
        widgets::ExperimentWizard* wizard = dock.openWizard();
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));
        auto* stages = wizard->findChild<QListWidget*>("stageList");
        const QList<QListWidgetItem*> five = stages->findItems("Stage 5 ", Qt::MatchStartsWith);
        QCOMPARE(five.size(), 1);
        QTest::mouseClick(stages->viewport(), Qt::LeftButton, {},
                          stages->visualItemRect(five.front()).center());
        next(wizard);

        auto* mujoco = wizard->findChild<QCheckBox*>("mujocoConfirmOde");
        QVERIFY(mujoco);
        QVERIFY(!mujoco->isChecked()); // off by default
        if (!sim::engineAvailable(sim::Engine::Mujoco)) {
            QVERIFY(!mujoco->isEnabled());
            QVERIFY(mujoco->toolTip().contains("no MuJoCo"));
            QSKIP("this build has no MuJoCo engine");
        }
        typeInto(wizard->findChild<QSpinBox*>("maxPopulation"), "6");
        typeInto(wizard->findChild<QSpinBox*>("evaluations"), "16");
        typeInto(wizard->findChild<QSpinBox*>("runs"), "2");
        typeInto(wizard->findChild<QDoubleSpinBox*>("cycleTime"), "0.8");
        QTest::mouseClick(mujoco, Qt::LeftButton, {}, QPoint(8, mujoco->height() / 2));
        QVERIFY(mujoco->isChecked());
        runStageAndCheck(wizard, "5");
        QVERIFY(wizard->plan().evolveOnMujoco);
        QCOMPARE(wizard->plan().model.engine, sim::Engine::Ode); // the project's model stays

        // The next stage, seeded by the coach, evolves on MuJoCo too.
        auto* nextStage = wizard->findChild<QPushButton*>("nextStage");
        QVERIFY(nextStage && nextStage->isEnabled());
        QTest::mouseClick(nextStage, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::StagePageId));
        next(wizard);
        runStageAndCheck(wizard, "6");
        QCOMPARE(wizard->findChild<QLabel*>("stageChecks")->text().split('\n').size(), 2);
        QCOMPARE(wizard->stageBests().size(), size_t(2));
        QTest::mouseClick(wizard->button(QWizard::FinishButton), Qt::LeftButton);
        QCOMPARE(document.project().evolution.size(), size_t(4));
        QVERIFY(QString::fromStdString(document.project().evolution.back().label)
                    .contains("on MuJoCo"));
    }
};

QTEST_MAIN(TestWizardMujoco)
#include "test_wizard_mujoco.moc"
