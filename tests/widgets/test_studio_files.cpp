// The studio's conveniences on the real main window (offscreen): files dropped on the window
// open where they belong (gait, project, data-set folder and its dataset.json, model, robot,
// campaign summary) with the menus' validation, a bad file and an unknown kind get a message;
// recent data sets
// and models; the Help window (golden image), the shortcuts list, "What's this" on the
// workbench's tables and the About box's library versions.
#include "campaign_window.h"
#include "common/resources.h"
#include "file_kind.h"
#include "file_opener.h"
#include "help_windows.h"
#include "main_window.h"
#include "project.h"
#include "project_actions.h"
#include "project_document.h"
#include "sim/engine.h"
#include "sim/model.h"
#include "widget_test_util.h"
#include "widgets/common/last_folder.h"
#include "widgets/evolution/campaign_chart.h"
#include "widgets/reality_gap/reality_gap_panel.h"
#include "widgets/view3d/robot_view_panel.h"

#include <qcustomplot.h>

#include <QDialog>
#include <QDropEvent>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QScrollBar>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QtTest>

using namespace gs;
using namespace gs::studio;

namespace {
const char* kSummaryHeader = "stage,evaluations,runs,mean_best_fitness,sd_best_fitness,"
                             "min_best_fitness,max_best_fitness,mean_best_speed_mps\n";
} // namespace

class TestStudioFiles : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::unique_ptr<QSettings> settings_;
    std::unique_ptr<ProjectDocument> document_;
    std::unique_ptr<MainWindow> window_;
    QStringList messages_;

    static void write(const QString& path, const QByteArray& text) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text);
    }

    /// Drops `paths` on the main window as a file manager would, and lets the drop finish.
    bool drop(const QStringList& paths) {
        QMimeData mime;
        QList<QUrl> urls;
        for (const QString& p : paths)
            urls << QUrl::fromLocalFile(p);
        mime.setUrls(urls);
        const QPoint at = window_->rect().center();
        QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window_.get(), &enter);
        if (!enter.isAccepted())
            return false;
        QDropEvent dropEvent(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window_.get(), &dropEvent);
        QTest::qWait(50); // the drop opens its files after it returns
        return dropEvent.isAccepted();
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        settings_ = std::make_unique<QSettings>(dir_.filePath("s.ini"), QSettings::IniFormat);
        document_ = std::make_unique<ProjectDocument>(settings_.get(), dir_.filePath("autosave"));
        window_ = std::make_unique<MainWindow>(document_.get(), settings_.get(),
                                               widgets::ViewBackend::Headless);
        window_->projectActions()->setQuiet(true);
        window_->fileOpener()->setQuiet(true);
        connect(window_->fileOpener(), &FileOpener::message, this,
                [this](const QString& m) { messages_ << m; });
        connect(window_->projectActions(), &ProjectActions::message, this,
                [this](const QString& m) { messages_ << m; });
        window_->resize(1400, 900);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QVERIFY(window_->acceptDrops());
    }

    void engineMenuSetsTheModelsEngine() {
        QMenu* menu = nullptr;
        for (QMenu* m : window_->findChildren<QMenu*>())
            if (m->title().contains("engine"))
                menu = m;
        QVERIFY(menu);
        const QList<QAction*> actions = menu->actions();
        QCOMPARE(actions.size(), 2);
        QVERIFY(actions[0]->isChecked()); // ODE, the default
        QCOMPARE(actions[1]->isEnabled(), sim::engineAvailable(sim::Engine::Mujoco));
        if (!actions[1]->isEnabled())
            return;
        actions[1]->trigger();
        QCOMPARE(document_->project().model.engine, sim::Engine::Mujoco);
        QVERIFY(actions[1]->isChecked());
        actions[0]->trigger();
        QCOMPARE(document_->project().model.engine, sim::Engine::Ode);
    }

    void kindsAreTellApartByNameAndFormat() {
        QCOMPARE(detectFileKind(QString::fromStdString(resourcePath("gaits/crawl.json"))).kind,
                 FileKind::Gait);
        QCOMPARE(detectFileKind(QString::fromStdString(resourcePath("robots/ragno-v1.json"))).kind,
                 FileKind::Robot);
        const QString ds = QString::fromStdString(resourcePath("examples/backlash-example"));
        QCOMPARE(detectFileKind(ds).kind, FileKind::Dataset);
        const FileKindResult json = detectFileKind(ds + "/dataset.json");
        QCOMPARE(json.kind, FileKind::Dataset);
        QCOMPARE(QDir(json.path), QDir(ds));
        QCOMPARE(detectFileKind(ds + "/exp1.csv").kind, FileKind::Unknown);
        QCOMPARE(detectFileKind(dir_.path()).kind, FileKind::Unknown); // a folder, no dataset.json
        // a CSV by its header: a campaign summary (either axis), not a run's history
        write(dir_.filePath("fig14.csv"),
              QByteArray(kSummaryHeader) + "2,50,3,0.1,0,0.1,0.1,0.1\n");
        QCOMPARE(detectFileKind(dir_.filePath("fig14.csv")).kind, FileKind::CampaignSummary);
        QByteArray byIteration = kSummaryHeader;
        byIteration.replace("stage,evaluations,", "stage,iteration,");
        write(dir_.filePath("by-iteration.CSV"), byIteration);
        QCOMPARE(detectFileKind(dir_.filePath("by-iteration.CSV")).kind, FileKind::CampaignSummary);
        write(dir_.filePath("h-stage2-seed1.csv"),
              "iteration,evaluations,best,mean,population,best_speed_mps\n0,4,0.1,0,4,0.1\n");
        const FileKindResult history = detectFileKind(dir_.filePath("h-stage2-seed1.csv"));
        QCOMPARE(history.kind, FileKind::Unknown);
        QVERIFY2(history.reason.contains("h-stage2-seed1.csv") &&
                     history.reason.contains("not a campaign summary"),
                 qPrintable(history.reason));
        QCOMPARE(fileKindName(FileKind::CampaignSummary), QString("campaign summary"));
    }

    void droppedCampaignSummaryOpensItsChart() {
        const QString path = dir_.filePath("campaign-fig14.csv");
        write(path, QByteArray(kSummaryHeader) + "2,50,10,0.02,0.01,0.01,0.04,0.02\n"
                                                 "2,100,10,0.05,0.01,0.03,0.07,0.05\n"
                                                 "4,50,10,0.06,0.02,0.03,0.09,0.06\n");
        QVERIFY(drop({path}));
        const auto windows = [this] { return window_->findChildren<CampaignWindow*>(); };
        QCOMPARE(windows().size(), 1);
        CampaignWindow* shown = windows().front();
        QVERIFY(shown->isVisible());
        QVERIFY2(shown->windowTitle().contains("campaign-fig14.csv"),
                 qPrintable(shown->windowTitle()));
        QCOMPARE(shown->chart()->stageCount(), 2);
        QCOMPARE(shown->chart()->meanGraph(0)->name(), QString("stage 2 (10 seeds)"));
        // the same file again: the same window, reloaded
        write(path, QByteArray(kSummaryHeader) + "6,50,3,0.02,0.01,0.01,0.04,0.02\n");
        QVERIFY(window_->fileOpener()->open(path));
        QCOMPARE(windows().size(), 1);
        QCOMPARE(shown->chart()->stageCount(), 1);
        // a malformed summary: the reader's message names the file, line and cell
        const QString bad = dir_.filePath("bad-fig14.csv");
        write(bad, QByteArray(kSummaryHeader) + "2,50,10,0.02,0.01,0.01,0.04,0.02\n"
                                                "2,100,ten,0.05,0.01,0.03,0.07,0.05\n");
        QVERIFY(drop({bad}));
        const QString error = window_->fileOpener()->lastError();
        QVERIFY2(error.contains("bad-fig14.csv") && error.contains("line 3") &&
                     error.contains("runs") && error.contains("ten"),
                 qPrintable(error));
        QCOMPARE(windows().size(), 1);
        // File ▸ Open campaign summary… is there
        bool inMenu = false;
        for (QAction* a : window_->findChildren<QAction*>())
            inMenu = inMenu || a->text().contains("campaign summary");
        QVERIFY(inMenu);
        shown->close();
        QTest::qWait(10);
    }

    void droppedGaitJoinsTheGaitList() {
        const int before = int(document_->project().gaits.size());
        QVERIFY(drop({QString::fromStdString(resourcePath("gaits/crawl.json"))}));
        QCOMPARE(int(document_->project().gaits.size()), before + 1);
        QCOMPARE(document_->project().gaits.back().name,
                 gait::loadGait(resourcePath("gaits/crawl.json")).name);
    }

    void droppedBrokenGaitIsRefusedWithTheLoadersMessage() {
        const int before = int(document_->project().gaits.size());
        const QString bad = dir_.filePath("bad-gait.json");
        write(bad, R"({"format": "gaitstudio-gait", "version": 1, "name": "x",
                      "encoding": "discrete", "steps": 2, "legs": [[1, 2]]})");
        QVERIFY(drop({bad}));
        QCOMPARE(int(document_->project().gaits.size()), before);
        // The same message the Import gait menu gives: it names the file.
        const QString error = window_->fileOpener()->lastError();
        QVERIFY2(error.contains("bad-gait.json"), qPrintable(error));
        QVERIFY(window_->projectActions()->lastError() == error);
    }

    void droppedUnknownFileGetsAMessage() {
        const QString text = dir_.filePath("notes.txt");
        write(text, "hello");
        messages_.clear();
        QVERIFY(drop({text}));
        QVERIFY2(window_->fileOpener()->lastError().contains("notes.txt"),
                 qPrintable(window_->fileOpener()->lastError()));
        QVERIFY(!messages_.isEmpty());
        const QString other = dir_.filePath("other.json");
        write(other, R"({"format": "something-else"})");
        QVERIFY(drop({other}));
        QVERIFY2(window_->fileOpener()->lastError().contains("something-else"),
                 qPrintable(window_->fileOpener()->lastError()));
    }

    void droppedDatasetFolderAndItsJsonOpenInTheRealityGapDock() {
        const QString ds = QString::fromStdString(resourcePath("examples/backlash-example"));
        QVERIFY(drop({ds + "/dataset.json"}));
        QVERIFY(window_->realityGapPanel()->dataset());
        QCOMPARE(QDir(QString::fromStdString(window_->realityGapPanel()->dataset()->folder)),
                 QDir(ds));
        window_->realityGapPanel()->runner()->cancel();
        QVERIFY(drop({ds}));
        QVERIFY(window_->realityGapPanel()->dataset());
        window_->realityGapPanel()->runner()->cancel();
        QCOMPARE(QDir(window_->fileOpener()->recentDatasets().value(0)), QDir(ds));
        QCOMPARE(QDir(widgets::lastFolder("dataset")), QDir(QFileInfo(ds).absolutePath()));
        // A broken data set: the dock's own message, the open one stays.
        QTemporaryDir broken;
        write(broken.filePath("dataset.json"),
              R"({"format": "gait-measurements", "version": 1, "robot": "ragno-v1",
                  "experiments": [{"id": "a", "file": "a.csv", "setup": "hanging",
                  "score": "trajectory", "channels": ["foot1_x"]}]})");
        QVERIFY(drop({broken.path()}));
        QVERIFY2(window_->fileOpener()->lastError().contains("setup"),
                 qPrintable(window_->fileOpener()->lastError()));
        QCOMPARE(QDir(QString::fromStdString(window_->realityGapPanel()->dataset()->folder)),
                 QDir(ds));
    }

    void droppedModelAndRobotBecomeTheProjectsModel() {
        sim::SimModel model = sim::defaultModel();
        model.name = "dropped model";
        model.base.servoGain_per_s = 7.25;
        const QString modelPath = dir_.filePath("model.json");
        sim::saveModel(model, modelPath.toStdString());
        QVERIFY(drop({modelPath}));
        QCOMPARE(document_->project().model.name, std::string("dropped model"));
        QCOMPARE(document_->project().model.base.servoGain_per_s, 7.25);
        QCOMPARE(window_->fileOpener()->recentModels().value(0),
                 QFileInfo(modelPath).absoluteFilePath());

        // A robot file replaces the robot and keeps the model's parameters.
        QFile robotFile(QString::fromStdString(resourcePath("robots/ragno-v1.json")));
        QVERIFY(robotFile.open(QIODevice::ReadOnly));
        QByteArray robot = robotFile.readAll();
        robot.replace("\"name\": \"Ragno\"", "\"name\": \"Ragno heavy\"");
        robot.replace("\"mass_kg\": 1.010", "\"mass_kg\": 1.250");
        const QString robotPath = dir_.filePath("robot.json");
        write(robotPath, robot);
        QVERIFY(drop({robotPath}));
        QCOMPARE(document_->project().model.robot.name, std::string("Ragno heavy"));
        QCOMPARE(document_->project().model.base.servoGain_per_s, 7.25);

        // A broken model is refused with the loader's message; the model stays.
        const QString bad = dir_.filePath("bad-model.json");
        write(bad, R"({"format": "gaitstudio-model", "version": 1, "base": {"k": "soft"}})");
        QVERIFY(drop({bad}));
        QVERIFY2(window_->fileOpener()->lastError().contains("bad-model.json"),
                 qPrintable(window_->fileOpener()->lastError()));
        QCOMPARE(document_->project().model.robot.name, std::string("Ragno heavy"));
    }

    // After the workbench adopts an identified model, the status bar names it (it kept saying
    // "Model: default").
    void statusBarNamesTheModelInUse() {
        auto* label = window_->findChild<QLabel*>("modelLabel");
        QVERIFY(label);
        sim::SimModel model = sim::defaultModel();
        model.name = "identified from backlash-example";
        auto result = std::make_shared<const ident::IdentifyResult>();
        emit window_->realityGapPanel()->modelIdentified(model, result);
        QCOMPARE(document_->project().model.name, model.name);
        QVERIFY2(label->text().contains("identified from backlash-example"),
                 qPrintable(label->text()));
    }

    void droppedProjectReplacesTheOpenOne() {
        Project p = defaultProject();
        p.name = "Dropped";
        p.gaits.push_back(gait::loadGait(resourcePath("gaits/crawl.json")));
        const QString path = dir_.filePath("dropped.gaitstudio");
        saveProject(p, path.toStdString());
        QVERIFY(drop({path}));
        QCOMPARE(QFileInfo(document_->path()), QFileInfo(path));
        QCOMPARE(document_->project().gaits.size(), p.gaits.size());
        QCOMPARE(document_->project().name, std::string("Dropped"));
        // A broken project: the Open menu's message, the project stays.
        const QString bad = dir_.filePath("broken.gaitstudio");
        write(bad, "{ nope");
        QVERIFY(drop({bad}));
        QVERIFY2(window_->fileOpener()->lastError().contains("broken.gaitstudio"),
                 qPrintable(window_->fileOpener()->lastError()));
        QCOMPARE(QFileInfo(document_->path()), QFileInfo(path));
    }

    void helpWindowShowsTheGuide() {
        QDialog* help = window_->showHelpWindow("helpWindow");
        QVERIFY(help);
        auto* browser = help->findChild<QTextBrowser*>("guideBrowser");
        QVERIFY(browser);
        const QString text = browser->toPlainText();
        for (const char* part : {"Gait Studio", "Reality gap", "held out", "PNG, SVG or PDF"})
            QVERIFY2(text.contains(part), part);
        help->resize(780, 600);
        QVERIFY(QTest::qWaitForWindowExposed(help));
        browser->verticalScrollBar()->setValue(0);
        std::string why;
        QVERIFY2(test::matchesGolden(help->grab().toImage(), "help_window", &why), why.c_str());
        QCOMPARE(window_->showHelpWindow("helpWindow"), help); // one at a time
        help->close();
    }

    void shortcutsListTheWindowsActions() {
        QDialog* d = window_->showHelpWindow("shortcutsWindow");
        auto* table = d->findChild<QTableWidget*>("shortcutsTable");
        QVERIFY(table);
        QStringList actions;
        for (int r = 0; r < table->rowCount(); ++r)
            actions << table->item(r, 0)->text() + " = " + table->item(r, 1)->text();
        const QString all = actions.join('\n');
        QVERIFY2(all.contains("Open = Ctrl+O"), qPrintable(all));
        QVERIFY2(all.contains("Play / pause = Space"), qPrintable(all));
        QVERIFY2(all.contains("Gait Studio guide = F1"), qPrintable(all));
        d->close();
    }

    void workbenchTablesExplainTheirColumns() {
        auto* gap = window_->realityGapPanel();
        const auto headerWhatsThis = [](QTableWidget* t, const QString& column) {
            for (int c = 0; c < t->columnCount(); ++c)
                if (t->horizontalHeaderItem(c)->text() == column)
                    return t->horizontalHeaderItem(c)->whatsThis();
            return QString();
        };
        auto* experiments = gap->findChild<QTableWidget*>("experimentTable");
        auto* diagnosis = gap->findChild<QTableWidget*>("diagnosisTable");
        QVERIFY(experiments && diagnosis);
        QVERIFY(!experiments->whatsThis().isEmpty());
        QVERIFY(!diagnosis->whatsThis().isEmpty());
        QVERIFY(headerWhatsThis(experiments, "Score").contains("trajectory"));
        QVERIFY(headerWhatsThis(experiments, "Weight").contains("held out"));
        QVERIFY(headerWhatsThis(diagnosis, "Held-out before").contains("never"));
        QVERIFY(headerWhatsThis(diagnosis, "\u0394BIC").contains("Bayesian"));
        // The header hands it out in "What's this" mode.
        QCOMPARE(experiments->model()->headerData(2, Qt::Horizontal, Qt::WhatsThisRole).toString(),
                 headerWhatsThis(experiments, "Score"));
    }

    void aboutNamesTheLibraryVersions() {
        const QString about = aboutText();
        for (const char* lib : {"Qt ", "ODE 0.", "Eigen 3.", "QCustomPlot 2.", "nlohmann-json 3."})
            QVERIFY2(about.contains(lib), qPrintable(lib + QString(" in ") + about));
        QVERIFY(about.contains(qVersion()));
    }

    void cleanupTestCase() {
        window_->realityGapPanel()->runner()->cancel();
        document_->newProject(); // not modified: the window closes without asking
        window_.reset();
    }
};

QTEST_MAIN(TestStudioFiles)
#include "test_studio_files.moc"
