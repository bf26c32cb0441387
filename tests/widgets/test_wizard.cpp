// A short evolution started from the experiment wizard of the main window, as a user clicks
// through it: the chart grows while it runs, the results list the best gait of each run, and
// the picked gait and the runs land in the project.
#include "evo/stages.h"
#include "evolution_dock.h"
#include "main_window.h"
#include "project_document.h"
#include "widget_test_util.h"
#include "widgets/evolution/experiment_wizard.h"
#include "widgets/evolution/fitness_chart.h"
#include "widgets/evolution/wizard_pages.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace gs;
using test::typeInto;

class TestWizard : public QObject {
    Q_OBJECT

private slots:
    void shortEvolutionFromTheWizard() {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        studio::ProjectDocument document(&settings, dir.path());
        studio::MainWindow window(&document, &settings, widgets::ViewBackend::Headless);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const size_t gaitsBefore = document.project().gaits.size();

        widgets::ExperimentWizard* wizard = window.evolutionDock()->openWizard();
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));
        // Stage page: pick stage 6 (the tripod rules), read the paper's result beside it.
        auto* stages = wizard->findChild<QListWidget*>("stageList");
        const QList<QListWidgetItem*> six = stages->findItems("Stage 6 ", Qt::MatchStartsWith);
        QCOMPARE(six.size(), 1);
        QTest::mouseClick(stages->viewport(), Qt::LeftButton, {},
                          stages->visualItemRect(six.front()).center());
        QVERIFY(wizard->findChild<QLabel*>("paperResult")->text().contains("0.098"));
        QTest::mouseClick(wizard->button(QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::SettingsPageId));
        // Settings: a tiny population and budget, two seeds, Ts = 0.8 s.
        typeInto(wizard->findChild<QSpinBox*>("maxPopulation"), "6");
        typeInto(wizard->findChild<QSpinBox*>("evaluations"), "24");
        typeInto(wizard->findChild<QSpinBox*>("runs"), "2");
        typeInto(wizard->findChild<QDoubleSpinBox*>("cycleTime"), "0.8");
        QTest::mouseClick(wizard->button(QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::RunPageId));
        QCOMPARE(wizard->plan().maxPopulation, 6);
        QCOMPARE(wizard->plan().runs, 2);
        QCOMPARE(wizard->plan().stage, std::string("6"));

        // The chart grows while the runs go on.
        auto* chart = wizard->findChild<widgets::FitnessChart*>("wizardChart");
        QVERIFY(chart);
        QTRY_VERIFY_WITH_TIMEOUT(chart->runCount() >= 1 && chart->pointCount(0) >= 1, 60000);
        auto* page = qobject_cast<widgets::RunPage*>(wizard->currentPage());
        QTRY_VERIFY_WITH_TIMEOUT(page->isComplete(), 120000);
        QCOMPARE(chart->runCount(), 2);
        QVERIFY(chart->pointCount(1) >= 2);
        QVERIFY(chart->replotCount() >= 1);
        // The project's chart shows the runs too.
        QCOMPARE(document.project().evolution.size(), size_t(2));
        QCOMPARE(window.evolutionDock()->chart()->runCount(), 2);

        QTest::mouseClick(wizard->button(QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(widgets::ExperimentWizard::ResultsPageId));
        auto* table = wizard->findChild<QTableWidget*>("resultsTable");
        QCOMPARE(table->rowCount(), 2);
        table->selectRow(1);
        QCOMPARE(wizard->pickedRun().value(), 1);
        QTest::mouseClick(wizard->button(QWizard::FinishButton), Qt::LeftButton);

        QCOMPARE(document.project().gaits.size(), gaitsBefore + 1);
        const gait::Gait& picked = document.project().gaits.back();
        QVERIFY(QString::fromStdString(picked.name).contains("seed 2"));
        QVERIFY(picked.rules.contralateral && picked.rules.ipsilateral);
        QCOMPARE(document.project().currentGait, int(gaitsBefore));
        QVERIFY(document.isModified());
        QCOMPARE(document.project().evolution[1].maxPopulation, 6);
        QVERIFY(document.project().evolution[1].evaluations >= 24);
    }

    void cancelStopsTheRun() {
        widgets::EvolutionRunner runner;
        widgets::ExperimentPlan plan;
        plan.model = sim::defaultModel();
        plan.stage = evo::stagePresets()[1].name; // stage 2
        plan.maxPopulation = 10;
        plan.maxEvaluations = 100000;
        plan.runs = 3;
        plan.cycleTime_s = 0.4;
        QSignalSpy finished(&runner, &widgets::EvolutionRunner::finished);
        QSignalSpy progress(&runner, &widgets::EvolutionRunner::progress);
        QVERIFY(runner.start(plan));
        QVERIFY(progress.wait(30000));
        runner.cancel();
        QVERIFY(finished.wait(30000));
        QCOMPARE(finished.front().front().toBool(), true);
        QVERIFY(runner.outcomes().size() <= 1);
        if (!runner.outcomes().empty())
            QCOMPARE(runner.outcomes().front().result.stopReason, evo::StopReason::Cancelled);
    }
};

QTEST_MAIN(TestWizard)
#include "test_wizard.moc"
