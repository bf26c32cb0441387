// libFuzzer target: the daemon's protocol logic (robotd::RobotController with its gait store,
// gait player and login guard, over the simulated robot) fed a sequence of frames on three
// links (two TCP clients at different addresses, the serial line), decoded from the input:
// HELLOs (right, wrong or no token; good or bad version and joint count), SET_REFS, PLAY,
// STOP, ESTOP, CLEAR_ESTOP, SET_SETUP, STATUS_REQUEST, uploads, frames of the robot's own
// types, raw bytes through the frame decoder, time passing, a simulation blowing up, links
// closing and reopening.
// Invariants: nothing throws; every frame the robot sends encodes; nothing is sent on a
// closed link; FEEDBACK, MOCAP and HEARTBEAT go only to a link that got a HELLO_REPLY; an
// ESTOP frame leaves the robot e-stopped, and only CLEAR_ESTOP leaves that state; valid
// slots lie within the slot count.
#include "fuzz_input.h"
#include "link/decoder.h"
#include "robot/robot.h"
#include "robot_controller.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

using namespace gs;
using namespace gs::link;

namespace {
using fuzz::check;
using fuzz::Reader;

class FuzzLink : public robotd::HostLink {
public:
    FuzzLink(std::string name, std::string address)
        : name_(std::move(name)), address_(std::move(address)) {}
    void send(const Message& m) override {
        check(open, "a frame sent on a closed link");
        const MessageType t = messageType(m);
        if (t == MessageType::HelloReply)
            admitted = true;
        if (t == MessageType::Feedback || t == MessageType::Mocap || t == MessageType::Heartbeat)
            check(admitted, "FEEDBACK, MOCAP or HEARTBEAT to a link never admitted");
        encode(m, seq_++); // throws for a field beyond its limit
    }
    void restartSequence() override { seq_ = 0; }
    void closeSoon() override { closing = true; }
    std::string name() const override { return name_; }
    std::string peerAddress() const override { return address_; }

    bool open = false, closing = false, admitted = false;
    FrameDecoder decoder;
    uint16_t hostSeq = 0;

private:
    std::string name_, address_;
    uint16_t seq_ = 0;
};

const char* kToken = "owner-token";

// The robot's hardware as the controller sees it, without the physics (which has
// tests of its own and would make each input take seconds): the joints follow the
// references at once, or at the safe speed; the input can make the state "blow up".
class FuzzHardware : public robotd::RobotHardware {
public:
    FuzzHardware() : robot_(robot::loadDefaultRobot()) {}
    const robot::RobotDescription& robot() const override { return robot_; }
    void setSetup(sim::Setup) override { *this = FuzzHardware(robot_); }
    void command(const robot::JointArray& refs, bool safeSpeed) override {
        target_ = refs;
        safe_ = safeSpeed;
        if (!safe_)
            q_ = refs;
    }
    void holdPresentPose() override { target_ = q_, safe_ = false; }
    void step() override {
        for (size_t j = 0; j < q_.size() && safe_; ++j)
            q_[j] += std::clamp(target_[j] - q_[j], -0.06, 0.06); // 60 deg/s
    }
    robotd::RobotSample sample() override {
        robotd::RobotSample s;
        s.q_deg = q_;
        return s;
    }
    bool blewUp() const override { return blewUp_; }
    void recover() override { setSetup(sim::Setup::Floor); }
    bool blewUp_ = false;

private:
    explicit FuzzHardware(const robot::RobotDescription& r) : robot_(r) {}
    robot::RobotDescription robot_;
    robot::JointArray q_{}, target_{};
    bool safe_ = false;
};

Message hello(Reader& in) {
    Hello h;
    const uint8_t how = in.u8();
    h.token = how & 1 ? kToken : how & 2 ? in.text(kMaxTokenSize) : "";
    if (how & 4)
        h.protocolVersion = in.u16();
    if (how & 8)
        h.jointCount = in.u8();
    h.capabilities = in.u32();
    h.feedbackRate_hz = in.u8();
    h.name = in.text(kMaxNameSize);
    return h;
}

Message upload(Reader& in, int kind) {
    switch (kind) {
    case 0:
        return UploadBegin{in.u8(), in.u32(), in.u16(), in.u32()};
    case 1: {
        UploadChunk c;
        c.index = in.u16();
        c.data.resize(in.u8());
        for (auto& b : c.data)
            b = in.u8();
        return c;
    }
    case 2:
        return UploadEnd{in.u8(), in.u32(), in.u32()};
    default:
        return UploadAbort{in.u8()};
    }
}

/// The message of op 0..13 (op 12: a type only the robot sends, or an ERROR or HEARTBEAT).
Message message(Reader& in, uint8_t op) {
    switch (op) {
    case 0:
        return hello(in);
    case 1: {
        SetRefs r;
        for (auto& v : r.refs_cdeg)
            v = int16_t(in.u16());
        return r;
    }
    case 2:
        return Play{in.u8(), uint16_t(in.u8() % 4)};
    case 3:
        return Stop{};
    case 4:
        return EStop{};
    case 5:
        return ClearEStop{};
    case 6:
        return SetSetup{SimSetup(in.u8() % 4)};
    case 7:
        return StatusRequest{};
    case 8:
    case 9:
    case 10:
    case 11:
        return upload(in, op - 8);
    default:
        switch (in.u8() % 5) {
        case 0:
            return Error{ErrorCode(in.u8()), in.text(16)};
        case 1:
            return Heartbeat{in.u32()};
        case 2:
            return Status{};
        case 3:
            return Ack{in.u16(), MessageType(in.u8())};
        default:
            return Feedback{};
        }
    }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const FuzzHardware fresh;
    FuzzHardware robot = fresh;
    Reader in{data, size};
    robotd::AuthGuard auth(kToken, in.u8() & 1);
    robotd::ControllerConfig config;
    config.helloTimeout_ms = 400;
    config.store.gaitSlots = 4;
    config.store.silenceTimeout_ms = 300;
    robotd::RobotController controller(robot, auth, config, [](const std::string&) {});
    std::array<FuzzLink, 3> links{FuzzLink("tcp 10.0.0.1:1", "10.0.0.1"),
                                  FuzzLink("tcp 10.0.0.2:1", "10.0.0.2"),
                                  FuzzLink("pty /dev/pts/0", "pty")};
    for (auto& l : links) {
        l.open = true;
        controller.linkOpened(&l);
    }
    int64_t simulated_ms = 0; // bounded, so that one input stays fast
    for (int step = 0; step < 300 && in.left > 0; ++step) {
        const uint8_t op = in.u8() % 18;
        FuzzLink& link = links[in.u8() % 3];
        const bool wasEStopped = controller.state() == RobotState::EStopped;
        if (op <= 12 && link.open) {
            const Message m = message(in, op);
            controller.frame(&link, DecodedFrame{link.hostSeq++, m});
            if (op == 4)
                check(controller.state() == RobotState::EStopped, "ESTOP did not e-stop");
        } else if (op == 13 && link.open) { // raw bytes through the decoder, as the server does
            std::vector<uint8_t> bytes(in.u8() % 64);
            for (auto& b : bytes)
                b = in.u8();
            const FrameDecoder::Stats before = link.decoder.stats();
            link.decoder.feed(bytes.data(), bytes.size());
            while (auto f = link.decoder.next())
                if (link.open)
                    controller.frame(&link, *f);
            const FrameDecoder::Stats after = link.decoder.stats();
            controller.decodeErrors(&link,
                                    after.crcErrors + after.lengthErrors + after.payloadErrors >
                                        before.crcErrors + before.lengthErrors +
                                            before.payloadErrors,
                                    after.unknownTypes > before.unknownTypes);
        } else if (op == 14 && simulated_ms < 3000) {
            const int64_t d = in.u8() + (in.u8() & 1 ? 700 : 0);
            simulated_ms += d;
            controller.advanceTo(controller.now_ms() + d);
        } else if (op == 15 && link.open) {
            controller.outgoingOverflow(&link, 1 << 20);
            link.closing = true;
        } else if (op == 16 && link.open) {
            robot.blewUp_ = true; // the simulation became unstable
            controller.advanceTo(controller.now_ms() + 1);
            robot.blewUp_ = false;
        } else if (op == 17 && !link.open) { // a new connection from the same place
            link.open = true;
            link.closing = link.admitted = false;
            link.decoder.reset();
            controller.linkOpened(&link);
        }
        if (wasEStopped && controller.state() != RobotState::EStopped)
            check(op == 5, "left ESTOP without CLEAR_ESTOP");
        for (auto& l : links)
            if (l.open && l.closing && l.peerAddress() != "pty") { // the server closes it
                l.open = false;
                controller.linkClosed(&l);
            }
        check((controller.store().validMask() >> config.store.gaitSlots) == 0, "slot beyond count");
    }
    for (auto& l : links)
        if (l.open)
            controller.linkClosed(&l);
    return 0;
}
