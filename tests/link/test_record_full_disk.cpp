// Recording from the robot onto a disk that fills up (injected: every write from a point on
// fails with ENOSPC, gs::io::failNthCall): the robot is told to STOP, the failure reaches the
// outcome's message (no exception escapes the Qt slots), and the rows written before the disk
// filled stay loadable, the experiment marked incomplete.
#include "common/io_fault.h"
#include "ident/dataset.h"
#include "link/recording/experiment_recording.h"
#include "link_test_util.h"
#include "robotd_process.h"

#include <QTemporaryDir>
#include <QTest>
#include <cerrno>
#include <cstring>

using namespace linktest;

namespace {

gs::link::PlannedExperiment standPlan() {
    gs::link::PlannedExperiment p;
    p.entry.id = "fill1";
    p.entry.title = "neutral on the stand while the disk fills";
    p.entry.file = "fill1.csv";
    p.entry.setup = gs::ident::Setup::Stand;
    p.entry.channels = {"q1_1"};
    p.measuredColumns = {"q1_1", "q1_2", "q1_3"};
    p.duration_s = 3.0;
    p.steps_deg.assign(30, gs::robot::JointArray{});
    for (size_t k = 0; k < p.steps_deg.size(); ++k)
        p.steps_deg[k][0] = 0.5 * double(k);
    return p;
}

} // namespace

class TestRecordFullDisk : public QObject {
    Q_OBJECT
private slots:
    void cleanup() { gs::io::clearFailure(); }

    void fullDiskStopsTheRobotAndKeepsTheRows() {
        RobotdProcess robotd;
        QVERIFY2(robotd.start(), qPrintable(robotd.log()));
        RobotClient::Options co;
        co.feedbackRate_hz = 100;
        auto client = connectClient(robotd.tcpUrl(), co);
        QVERIFY(client->isConnected());
        QTemporaryDir tmp;
        gs::link::RecordOptions o;
        o.folder = tmp.filePath("session").toStdString();
        o.rest_s = 0.2;
        gs::link::ExperimentRecording rec(*client, standPlan(), o);

        bool armed = false;
        int stopsAfterFull = 0;
        bool stopAcked = false;
        QObject::connect(&rec, &gs::link::ExperimentRecording::progress, &rec,
                         [&](double t, double) {
                             if (!armed && t >= 1.0) { // the disk is full from the next write on
                                 armed = true;
                                 gs::io::failNthCall(1, ENOSPC, gs::io::Op::Write, true);
                             }
                         });
        QObject::connect(client.get(), &RobotClient::commandFinished, &rec,
                         [&](quint16, MessageType type, bool ok, const QString&) {
                             if (armed && type == MessageType::Stop) {
                                 ++stopsAfterFull;
                                 stopAcked = stopAcked || ok;
                             }
                         });
        rec.start();
        QVERIFY(waitFor([&] { return rec.isFinished(); }, 20000));
        gs::io::clearFailure();

        const gs::link::RecordOutcome& out = rec.outcome();
        qInfo("outcome: %zu rows, message: %s", out.rows, out.message.c_str());
        QVERIFY(armed);
        QVERIFY(!out.startFailed);
        QVERIFY(!out.complete);
        // The user sees why: the file and the system's reason.
        QVERIFY2(out.message.find("fill1.csv") != std::string::npos, out.message.c_str());
        QVERIFY2(out.message.find(std::strerror(ENOSPC)) != std::string::npos, out.message.c_str());
        QVERIFY2(out.message.find("dataset.json") != std::string::npos, out.message.c_str());
        // The robot was told to stop and said so.
        QCOMPARE(stopsAfterFull, 1);
        QVERIFY(stopAcked);
        QVERIFY(client->isConnected());

        // What reached the disk before it filled is a loadable, incomplete experiment.
        const gs::ident::Dataset ds = gs::ident::loadDataset(o.folder);
        const gs::ident::Experiment* x = ds.find("fill1");
        QVERIFY(x);
        QVERIFY(x->incomplete);
        QCOMPARE(x->table.rows(), out.rows);
        QVERIFY(out.rows >= 10 && out.rows < 301); // rows from t = 0 to about 1 s
    }
};

QTEST_GUILESS_MAIN(TestRecordFullDisk)
#include "test_record_full_disk.moc"
