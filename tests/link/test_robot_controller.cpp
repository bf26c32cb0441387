// The daemon's protocol logic (robotd::RobotController) in-process, over a robot whose state
// the test can make blow up. Regression tests for what fuzz_robot_controller found.
#include "robot/robot.h"
#include "robot_controller.h"

#include <QtTest>
#include <vector>

using namespace gs;
using namespace gs::link;

namespace {

class TestHardware : public robotd::RobotHardware {
public:
    TestHardware() : robot_(robot::loadDefaultRobot()) {}
    const robot::RobotDescription& robot() const override { return robot_; }
    void setSetup(sim::Setup) override { refs = {}; }
    void command(const robot::JointArray& r, bool) override { refs = r; }
    void holdPresentPose() override {}
    void step() override {}
    robotd::RobotSample sample() override { return {}; }
    bool blewUp() const override { return unstable; }
    void recover() override {
        unstable = false;
        ++recoveries;
    }
    robot::JointArray refs{};
    bool unstable = false;
    int recoveries = 0;

private:
    robot::RobotDescription robot_;
};

class TestLink : public robotd::HostLink {
public:
    void send(const Message& m) override { sent.push_back(m); }
    void restartSequence() override {}
    void closeSoon() override {}
    std::string name() const override { return "tcp 127.0.0.1:1"; }
    std::string peerAddress() const override { return "127.0.0.1"; }
    std::vector<Message> sent;
};

bool nackedWith(const TestLink& link, uint16_t seq, ErrorCode code) {
    for (const auto& m : link.sent)
        if (const auto* n = std::get_if<Nack>(&m); n && n->ackedSeq == seq && n->code == code)
            return true;
    return false;
}

} // namespace

class TestRobotController : public QObject {
    Q_OBJECT
private slots:
    // fuzz_robot_controller: a simulation that blew up while e-stopped was reset and the
    // robot went to IDLE, so SET_REFS moved it again without CLEAR_ESTOP.
    void estopStaysLatchedThroughABlowUp() {
        TestHardware hardware;
        robotd::AuthGuard auth("", false);
        robotd::RobotController controller(hardware, auth, {}, [](const std::string&) {});
        TestLink link;
        controller.linkOpened(&link);
        Hello hello;
        hello.feedbackRate_hz = 0;
        controller.frame(&link, {0, hello});
        controller.frame(&link, {1, EStop{}});
        QCOMPARE(controller.state(), RobotState::EStopped);

        hardware.unstable = true;
        controller.advanceTo(controller.now_ms() + 5);
        QCOMPARE(hardware.recoveries, 1);
        QCOMPARE(controller.state(), RobotState::EStopped);

        SetRefs refs;
        refs.refs_cdeg.fill(1000);
        controller.frame(&link, {2, refs});
        QVERIFY(nackedWith(link, 2, ErrorCode::EStopActive));
        QCOMPARE(hardware.refs[0], 0.0);

        controller.frame(&link, {3, ClearEStop{}});
        controller.frame(&link, {4, refs});
        QCOMPARE(controller.state(), RobotState::Streaming);
        QVERIFY(hardware.refs[0] != 0.0);
        controller.linkClosed(&link);
    }

    // Outside ESTOP a blow-up still ends the motion: the robot is at rest, IDLE.
    void blowUpWhileStreamingGoesIdle() {
        TestHardware hardware;
        robotd::AuthGuard auth("", false);
        robotd::RobotController controller(hardware, auth, {}, [](const std::string&) {});
        TestLink link;
        controller.linkOpened(&link);
        Hello hello;
        hello.feedbackRate_hz = 0;
        controller.frame(&link, {0, hello});
        SetRefs refs;
        refs.refs_cdeg.fill(500);
        controller.frame(&link, {1, refs});
        QCOMPARE(controller.state(), RobotState::Streaming);
        hardware.unstable = true;
        controller.advanceTo(controller.now_ms() + 5);
        QCOMPARE(controller.state(), RobotState::Idle);
        controller.linkClosed(&link);
    }
};

QTEST_APPLESS_MAIN(TestRobotController)
#include "test_robot_controller.moc"
