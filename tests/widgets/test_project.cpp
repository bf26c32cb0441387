// The project file: save, reopen and compare; broken files leave the open project untouched
// and name what is wrong; autosave and crash recovery.
#include "common/io_fault.h"
#include "main_window.h"
#include "project_actions.h"
#include "project_document.h"
#include "sim/parameters.h"
#include "widget_test_util.h"
#include "widgets/view3d/robot_view_panel.h"

#include <QStatusBar>
#include <cerrno>
#include <cstring>

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

using namespace gs;
using namespace gs::studio;

class TestProject : public QObject {
    Q_OBJECT

    static void write(const QString& path, const QByteArray& text) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text);
    }

    static Project richProject(const QString& folder) {
        Project p = defaultProject();
        p.name = "Test";
        p.gaits[0].states[0][1] = 1;
        p.gaits[0].applyRules();
        p.currentGait = 1;
        p.model.base.servoGain_per_s = 9.5;
        sim::setEffectEnabled(p.model, "backlash", true);
        p.datasets = {(folder + "/data/baseline").toStdString(), "/elsewhere/backlash"};
        EvolutionRecord r;
        r.label = "stage 6, seed 3";
        r.stage = "6";
        r.seed = 3;
        r.maxPopulation = 30;
        r.evaluations = 120;
        r.stopReason = "max_evaluations";
        r.history = {{0, 10, -0.5, -0.7, 8, 0.01}, {8, 26, 0.081, -0.2, 11, 0.081}};
        r.best = p.gaits[0];
        r.bestSpeed_mps = 0.081;
        r.bestFitness = 0.081;
        r.bestFeasible = true;
        r.engine = sim::Engine::Mujoco;
        r.crossEngine.done = true;
        r.crossEngine.engine = sim::Engine::Ode;
        r.crossEngine.speed_mps = 0.0945;
        r.crossEngine.difference = 0.1667;
        r.crossEngine.flagged = true;
        r.crossEngine.note = "16.7 % apart";
        p.evolution.push_back(r);
        IdentificationRecord id;
        id.dataset = p.datasets[0];
        id.effects = {"backlash"};
        id.parameters = {{"k", 9.5}, {"backlash.width_deg", 2.5}};
        id.errorBefore = 1.5;
        id.errorAfter = 0.5;
        p.identification.push_back(id);
        return p;
    }

private slots:
    void firstStartIsTheBundledRagnoWithTheTripod() {
        QTemporaryDir dir;
        ProjectDocument doc(nullptr, dir.path());
        QCOMPARE(doc.project().model.robot.id, std::string("ragno-v1"));
        QCOMPARE(doc.project().gaits.front().name, std::string("Hand-designed tripod"));
        QVERIFY(!doc.isModified());
    }

    void saveReopenCompare() {
        QTemporaryDir dir;
        const Project p = richProject(dir.path());
        const QString path = dir.filePath("test.gaitstudio");
        saveProject(p, path.toStdString());
        const Project back = loadProject(path.toStdString());
        QCOMPARE(back.name, p.name);
        QCOMPARE(sim::modelToJson(back.model), sim::modelToJson(p.model));
        QVERIFY(back.gaits == p.gaits);
        QCOMPARE(back.datasets, p.datasets);
        QCOMPARE(back.evolution.size(), p.evolution.size());
        QVERIFY(back.evolution[0].history == p.evolution[0].history);
        QVERIFY(back.evolution[0].best == p.evolution[0].best);
        QVERIFY(back.evolution == p.evolution);
        QCOMPARE(back.evolution[0].engine, sim::Engine::Mujoco);
        QCOMPARE(back.evolution[0].crossEngine.speed_mps, 0.0945);
        QVERIFY(back.evolution[0].crossEngine.flagged);
        QVERIFY(back.identification == p.identification);
        QVERIFY(back == p);
        // Data sets inside the project folder are written relative to it.
        QVERIFY(QString::fromStdString(projectToText(p, dir.path().toStdString()))
                    .contains("\"data/baseline\""));

        // Through the document: edit, save, reopen in a second document.
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        ProjectDocument doc(&settings, dir.filePath("autosave"));
        gait::Gait g = doc.project().gaits[0];
        g.states[2][3] = 4;
        doc.setGait(0, g);
        QVERIFY(doc.isModified());
        const QString second = dir.filePath("second.gaitstudio");
        doc.saveAs(second);
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.recentFiles().front(), second);
        ProjectDocument other(nullptr, dir.filePath("autosave2"));
        other.open(second);
        QVERIFY(other.project() == doc.project());
        QCOMPARE(other.project().gaits[0].states[2][3], 4);
    }

    /// A project written before the cross-engine check (no "engine", no "cross_engine") opens
    /// with its runs on ODE, not checked.
    void runsWithoutTheCrossEngineCheckOpen() {
        QTemporaryDir dir;
        const Project p = richProject(dir.path());
        Json doc = Json::parse(projectToText(p, dir.path().toStdString()));
        doc["evolution"][0].erase("engine");
        doc["evolution"][0].erase("cross_engine");
        const QString path = dir.filePath("old.gaitstudio");
        write(path, QByteArray::fromStdString(doc.dump(2)));
        const Project back = loadProject(path.toStdString());
        QCOMPARE(back.evolution.size(), size_t(1));
        QCOMPARE(back.evolution[0].engine, sim::Engine::Ode);
        QVERIFY(!back.evolution[0].crossEngine.done);
        QCOMPARE(back.evolution[0].bestSpeed_mps, p.evolution[0].bestSpeed_mps);
    }

    void brokenFilesAreRefusedWithTheReason_data() {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << QByteArray("{ nope") << "broken.gaitstudio";
        QTest::newRow("wrong format")
            << QByteArray(R"({"format": "something", "version": 1})") << "format";
        QTest::newRow("newer") << QByteArray(R"({"format": "gaitstudio-project", "version": 7})")
                               << "newer";
        const Json good = Json::parse(projectToText(defaultProject(), "/tmp"));
        Json badState = good;
        badState["gaits"][0]["legs"][0][1] = 9;
        QTest::newRow("bad leg state")
            << QByteArray::fromStdString(badState.dump()) << "legs[0][1]";
        Json badCurrent = good;
        badCurrent["current_gait"] = 5;
        QTest::newRow("bad current gait")
            << QByteArray::fromStdString(badCurrent.dump()) << "current_gait";
        Json badModel = good;
        badModel["model"]["base"]["k"] = -3;
        QTest::newRow("bad model") << QByteArray::fromStdString(badModel.dump()) << "model";
    }
    void brokenFilesAreRefusedWithTheReason() {
        QFETCH(QByteArray, text);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const QString path = dir.filePath("broken.gaitstudio");
        write(path, text);
        ProjectDocument doc(nullptr, dir.path());
        gait::Gait g = doc.project().gaits[0];
        g.states[0][0] = 1;
        doc.setGait(0, g);
        const Project before = doc.project();
        QWidget window;
        ProjectActions actions(&doc, &window);
        actions.setQuiet(true);
        QVERIFY(!actions.openFile(path));
        QVERIFY2(actions.lastError().contains(expected), qPrintable(actions.lastError()));
        QVERIFY(doc.project() == before);
        QVERIFY(doc.isModified());
        QVERIFY(doc.path().isEmpty());
    }

    void brokenGaitImportIsRefused() {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad-gait.json");
        write(path, R"({"format": "gaitstudio-gait", "version": 1, "encoding": "discrete",
                       "control_period_s": 0.1, "steps": 2, "legs": [[0,0],[0,0],[0,0],[0,0],[0,0],[0,7]]})");
        ProjectDocument doc(nullptr, dir.path());
        const Project before = doc.project();
        QWidget window;
        ProjectActions actions(&doc, &window);
        actions.setQuiet(true);
        QVERIFY(!actions.importGait(path));
        QVERIFY2(actions.lastError().contains("legs[5][1]"), qPrintable(actions.lastError()));
        QVERIFY(doc.project() == before);
        QVERIFY(actions.importGait(QString::fromStdString(resourcePath("gaits/crawl.json"))));
        QCOMPARE(doc.project().gaits.size(), before.gaits.size() + 1);
    }

    void autosaveAndRecovery() {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        const QString autosave = dir.filePath("autosave");
        Project edited;
        {
            auto* doc = new ProjectDocument(&settings, autosave);
            gait::Gait g = doc->project().gaits[0];
            g.states[1][1] = 2;
            doc->setGait(0, g);
            doc->autosaveNow();
            edited = doc->project();
            QVERIFY(QFile::exists(doc->autosavePath()));
            // A crash: the document is never destroyed, the autosave copy stays.
            doc->setParent(nullptr);
            QFile::copy(doc->autosavePath(), dir.filePath("keep.gaitstudio"));
            delete doc; // removes the copy (a clean exit) ...
            QFile::copy(dir.filePath("keep.gaitstudio"), autosave + "/autosave.gaitstudio");
        } // ... which we put back as a crashed session would have left it.
        ProjectDocument next(&settings, autosave);
        const QString found = next.recoverableAutosave();
        QVERIFY(!found.isEmpty());
        next.recover(found);
        QVERIFY(next.project() == edited);
        QVERIFY(next.isModified());
    }

    // A full disk during autosave: the previous autosave copy stays whole and the main window
    // says so in its status bar (it used to be swallowed silently).
    void autosaveFailureIsShown() {
        QTemporaryDir dir;
        QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
        ProjectDocument doc(&settings, dir.filePath("autosave"));
        MainWindow window(&doc, &settings, widgets::ViewBackend::Headless);
        gait::Gait g = doc.project().gaits[0];
        g.states[1][1] = 2;
        doc.setGait(0, g);
        doc.autosaveNow();
        QFile f(doc.autosavePath());
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        QVERIFY(!before.isEmpty());

        g.states[2][1] = 3;
        doc.setGait(0, g);
        QSignalSpy failed(&doc, &ProjectDocument::autosaveFailed);
        io::failNthCall(1, ENOSPC, io::Op::Write);
        doc.autosaveNow();
        io::clearFailure();
        QCOMPARE(failed.count(), 1);
        const QString shown = window.statusBar()->currentMessage();
        QVERIFY2(shown.contains(doc.autosavePath()), qPrintable(shown));
        QVERIFY2(shown.contains(QString::fromUtf8(std::strerror(ENOSPC))), qPrintable(shown));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before); // the old copy is intact
        f.close();
        QCOMPARE(QDir(dir.filePath("autosave")).entryList(QDir::Files),
                 QStringList{"autosave.gaitstudio"});

        QSignalSpy recovered(&doc, &ProjectDocument::autosaveRecovered);
        doc.autosaveNow();
        QCOMPARE(recovered.count(), 1);
        QVERIFY(doc.autosaveError().isEmpty());
    }
};

QTEST_MAIN(TestProject)
#include "test_project.moc"
