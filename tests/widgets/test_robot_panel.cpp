// The Robot panel against a running gaitstudio-robotd, offscreen: type the address and
// Connect, live feedback in the joint table, jog a joint and watch it move there, Esc reaches
// the robot as ESTOP, Disconnect; an unsafe gait stops at the safety confirmer (injected in
// place of the modal dialog) unless overridden; the gait being edited recorded into a data
// set that "Open in workbench" hands on.
#include "ident/dataset.h"
#include "link/transport/robot_client.h"
#include "robotd_process.h"
#include "safety/safety_report.h"
#include "widget_test_util.h"
#include "widgets/robot_link/jog_control.h"
#include "widgets/robot_link/joint_feedback_table.h"
#include "widgets/robot_link/link_status_view.h"
#include "widgets/robot_link/robot_address_bar.h"
#include "widgets/robot_link/robot_connection_panel.h"
#include "widgets/robot_link/robot_gait_controls.h"
#include "widgets/robot_link/robot_recording_box.h"
#include "widgets/robot_link/safety_gate.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QShortcut>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

using namespace gs;
using widgets::RobotConnectionPanel;

namespace {

/// Leg 2 femur jumps 55 deg in one control step: the servo would need 2.4 steps.
gait::Gait unsafeGait() {
    gait::Gait g = gait::Gait::makeContinuous(16);
    g.name = "femur jump";
    for (int k = 4; k < 8; ++k)
        g.refs_deg[k][robot::jointIndex(1, 1)] = 55.0;
    return g;
}

} // namespace

class TestRobotPanel : public QObject {
    Q_OBJECT
    RobotdProcess robotd;

    /// Types the daemon's address into the panel and clicks Connect, as a user would.
    void connectByTyping(RobotConnectionPanel& panel) {
        QLineEdit* edit = panel.addressBar()->addressBox()->lineEdit();
        edit->selectAll();
        QTest::keyClick(edit, Qt::Key_Delete);
        QTest::keyClicks(edit, robotd.tcpUrl());
        QCOMPARE(panel.addressBar()->url(), robotd.tcpUrl());
        QTest::mouseClick(panel.addressBar()->connectButton(), Qt::LeftButton);
        QTRY_VERIFY2_WITH_TIMEOUT(panel.connectionText().startsWith("connected to"),
                                  qPrintable(panel.connectionText()), 30000);
    }

    void showActive(QWidget& w) {
        w.resize(520, 1100);
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
    }

private slots:
    void initTestCase() {
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        QVERIFY(!robotd.tcpUrl().isEmpty());
    }

    void connectJogEstopDisconnect() {
        RobotConnectionPanel panel;
        panel.setGaitProvider([] { return test::handTripod(); });
        showActive(panel);
        QVERIFY(!panel.estopShortcut()->isEnabled()); // no robot, no Esc
        QSignalSpy changed(&panel, &RobotConnectionPanel::connectionChanged);
        connectByTyping(panel);
        QVERIFY(changed.count() >= 2); // connecting, connected
        QVERIFY(panel.estopShortcut()->isEnabled());

        // Live feedback: the table refreshes and the link figures fill in.
        const int before = panel.jointTable()->updates();
        QTRY_VERIFY_WITH_TIMEOUT(panel.jointTable()->updates() >= before + 3, 15000);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.linkStatus()->statisticsText().contains("FEEDBACK 0.0"),
                                 3000);
        QDir().mkpath(GS_WIDGETS_OUTPUT_DIR); // a picture of the live panel, for people
        panel.grab().save(QString(GS_WIDGETS_OUTPUT_DIR) + "/robot-panel-connected.png");
        const int femur2 = robot::jointIndex(1, 1);
        QVERIFY2(std::abs(panel.jointTable()->measuredShown(femur2)) < 3,
                 qPrintable(QString::number(panel.jointTable()->measuredShown(femur2))));

        // Jog leg 2 femur to +25 deg: the measured angle follows.
        panel.jog()->select(1, 1, 25.0);
        QCOMPARE(panel.jog()->joint(), femur2);
        QTest::mouseClick(panel.jog()->jogButton(), Qt::LeftButton);
        QTRY_VERIFY2_WITH_TIMEOUT(
            std::abs(panel.jointTable()->measuredShown(femur2) - 25.0) < 2.0,
            qPrintable(QString::number(panel.jointTable()->measuredShown(femur2))), 15000);
        QTRY_VERIFY_WITH_TIMEOUT(panel.connectionText().contains("streaming"), 15000);

        // Esc anywhere in the application: ESTOP reaches the robot, which reports it.
        QTest::keyClick(panel.jointTable(), Qt::Key_Escape);
        QTRY_VERIFY2_WITH_TIMEOUT(panel.connectionText().contains("e-stopped"),
                                  qPrintable(panel.connectionText()), 15000);
        QTRY_VERIFY_WITH_TIMEOUT(robotd.log().contains("ESTOP"), 15000);
        // Frozen: jogging is refused while e-stopped, the joint stays where it was.
        const double frozen = panel.jointTable()->measuredShown(femur2);
        panel.jog()->select(1, 1, -20.0);
        QTest::mouseClick(panel.jog()->jogButton(), Qt::LeftButton);
        QTest::qWait(600);
        QVERIFY(std::abs(panel.jointTable()->measuredShown(femur2) - frozen) < 1.0);
        QTest::mouseClick(panel.findChild<QPushButton*>("clearEstopButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!panel.connectionText().contains("e-stopped"), 15000);

        // Disconnect: the same button.
        QCOMPARE(panel.addressBar()->connectButton()->text(), QString("Disconnect"));
        QTest::mouseClick(panel.addressBar()->connectButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(panel.connectionText(), QString("not connected"), 15000);
        QVERIFY(!panel.estopShortcut()->isEnabled());
        QCOMPARE(changed.last().at(0).toBool(), false);
    }

    void unsafeGaitAsksBeforeSending() {
        RobotConnectionPanel panel;
        gait::Gait gait = unsafeGait();
        panel.setGaitProvider([&gait] { return gait; });
        int asked = 0;
        bool answer = false;
        std::optional<safety::SafetyReport> shown;
        panel.safetyGate()->setConfirmer([&](const QString&, const safety::SafetyReport& r) {
            ++asked;
            shown = r;
            return answer;
        });
        showActive(panel);
        connectByTyping(panel);
        widgets::RobotGaitControls* controls = panel.gaitControls();

        // Refused: the confirmer was asked, with the reason, and nothing was uploaded.
        QSignalSpy progress(panel.client(), &link::RobotClient::uploadProgress);
        QTest::mouseClick(controls->uploadButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(asked, 1, 20000);
        QVERIFY(shown && !shown->passes());
        bool speedError = false;
        for (const safety::Finding& f : shown->errors())
            speedError |=
                f.check == safety::checks::kJointSpeed && f.joint == robot::jointIndex(1, 1);
        QVERIFY2(speedError, safety::reportText(*shown).c_str());
        QTRY_VERIFY_WITH_TIMEOUT(controls->message().contains("cancelled"), 15000);
        QTest::qWait(300);
        QCOMPARE(progress.count(), 0);
        QVERIFY(!panel.client()->isUploading());

        // "Override and send": the upload goes through and is verified by the robot.
        // The robot's 1 Hz STATUS can arrive while the upload is still running, before the slot
        // is valid: one is injected after the first chunk, and must not count as verification.
        answer = true;
        bool midUploadStatusSent = false;
        QString afterMidUploadStatus;
        const QMetaObject::Connection inject =
            connect(panel.client(), &link::RobotClient::uploadProgress, this, [&](int done, int) {
                if (midUploadStatusSent || done <= 0)
                    return;
                midUploadStatusSent = true;
                emit panel.client()->statusReceived(link::Status{});
                afterMidUploadStatus = controls->message();
            });
        QTest::mouseClick(controls->uploadButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(asked, 2, 20000);
        QTRY_VERIFY2_WITH_TIMEOUT(controls->message().contains("Verified"),
                                  qPrintable(controls->message()), 30000);
        disconnect(inject);
        QVERIFY(midUploadStatusSent);
        QVERIFY2(!afterMidUploadStatus.contains("not valid"), qPrintable(afterMidUploadStatus));
        QVERIFY(progress.count() > 0);

        // A safe gait is sent without asking. The gate's "passed" message is followed at once
        // by the upload's own messages, so it is read from the gate's signal, not the label.
        gait = test::handTripod();
        QSignalSpy gateMessages(panel.safetyGate(), &widgets::SafetyGate::message);
        QSignalSpy panelMessages(&panel, &RobotConnectionPanel::message);
        const qsizetype chunksBefore = progress.count();
        QTest::mouseClick(controls->uploadButton(), Qt::LeftButton);
        const auto said = [](const QSignalSpy& spy, const char* word) {
            for (const QList<QVariant>& m : spy)
                if (m.at(0).toString().contains(word))
                    return true;
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(said(gateMessages, "passed"), 20000);
        QTRY_VERIFY_WITH_TIMEOUT(said(panelMessages, "Verified"), 30000);
        QVERIFY(progress.count() > chunksBefore);
        QCOMPARE(asked, 2);
        panel.disconnectFromRobot();
    }

    void recordCurrentGaitThenOpenInWorkbench() {
        QTemporaryDir dir;
        RobotConnectionPanel panel;
        panel.setGaitProvider([] { return test::handTripod(); });
        showActive(panel);
        connectByTyping(panel);
        widgets::RobotRecordingBox* box = panel.recordingBox();
        box->setRecordSet(widgets::RecordSet::CurrentGait);
        const QString folder = dir.filePath("recorded");
        box->setFolder(folder);
        QVERIFY(!box->openButton()->isEnabled());
        QTest::mouseClick(box->recordButton(), Qt::LeftButton);
        QTRY_VERIFY2_WITH_TIMEOUT(box->status().startsWith("Done"), qPrintable(box->status()),
                                  30000);
        const ident::Dataset data = ident::loadDataset(folder.toStdString());
        QCOMPARE(data.experiments.size(), size_t(1));
        const ident::Experiment& e = data.experiments[0];
        QVERIFY(!e.incomplete);
        QCOMPARE(e.setup, ident::Setup::Floor);
        QVERIFY2(e.table.rows() > 50, qPrintable(QString::number(e.table.rows())));
        QVERIFY(e.table.has("trunk_y") && e.table.has("q2_2"));
        // The tripod walked forward on the virtual robot.
        QVERIFY(e.table.column("trunk_y").back() > 0.05);

        QVERIFY(box->openButton()->isEnabled());
        QSignalSpy open(&panel, &RobotConnectionPanel::openDatasetRequested);
        QTest::mouseClick(box->openButton(), Qt::LeftButton);
        QCOMPARE(open.count(), 1);
        QCOMPARE(open.at(0).at(0).toString(), folder);
        panel.disconnectFromRobot();
    }
};

QTEST_MAIN(TestRobotPanel)
#include "test_robot_panel.moc"
