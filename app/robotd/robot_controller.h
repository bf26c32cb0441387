#pragma once
// The robot side of the Ragno link protocol (docs/robot-protocol.md) over the simulated robot:
// the HELLO checks (token, version, joint count), one active host at a time, SET_REFS with
// clamping to the joint ranges and REF_CLAMPED reports, PLAY of uploaded gaits, STOP, ESTOP
// (freezes at once, refuses motion until CLEAR_ESTOP), the 300 ms watchdog (back to neutral at
// the safe speed), FEEDBACK at the negotiated rate with MOCAP after it when asked, HEARTBEAT,
// STATUS at 1 Hz and on changes, and SET_SETUP. Time is the robot's clock in ms, advanced by
// advanceTo() one simulation step at a time. Plain C++ (the server does the I/O).
#include "auth_guard.h"
#include "gait_player.h"
#include "gait_store.h"
#include "host_link.h"
#include "link/frame.h"
#include "robot_hardware.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gs::robotd {

struct ControllerConfig {
    std::string robotName = "Ragno (virtual)";
    int maxFeedbackRate_hz = 100;
    int watchdog_ms = 300;
    int heartbeatPeriod_ms = 200; // 5 Hz when nothing else went out
    int busyWindow_ms = 1000;     // a host silent for longer can be replaced by another
    int helloTimeout_ms = 5000;   // a connection without an accepted HELLO is closed after this
    GaitStore::Config store;
};

class RobotController {
public:
    using Log = std::function<void(const std::string&)>;

    RobotController(RobotHardware& robot, AuthGuard& auth, ControllerConfig config, Log log);

    void linkOpened(HostLink* link);
    /// The connection is gone: forget it (never touched again).
    void linkClosed(HostLink* link);
    void frame(HostLink* link, const link::DecodedFrame& frame);
    /// The link's decoder dropped frames since the last call (answered with ERROR at most
    /// once a second each).
    void decodeErrors(HostLink* link, bool badFrames, bool unknownTypes);

    /// The connection's unread output passed the cap: it is being dropped.
    void outgoingOverflow(HostLink* link, int64_t pending_bytes);

    /// What the defences against hostile clients did so far.
    struct Defences {
        uint64_t helloTimeouts = 0;    // connections closed for never being admitted
        uint64_t errorsSuppressed = 0; // "send HELLO first" ERRORs not sent (rate limit)
        uint64_t overflows = 0;        // connections dropped for not reading
        uint64_t authRejected = 0;     // wrong tokens
        uint64_t authLocked = 0;       // HELLOs from a locked-out address
        uint64_t floodsClosed = 0;     // connections closed for flooding before HELLO
    };
    const Defences& defences() const { return defences_; }

    /// Steps the simulation until the robot clock reads `robotTime_ms`.
    void advanceTo(int64_t robotTime_ms);
    /// Where the robot clock should be by the wall clock (ahead of now_ms() while the
    /// simulation catches up). Frames are stamped with it, so a simulation catching up never
    /// makes the watchdog trip before 300 ms of real silence.
    void setRealTimeSource(std::function<int64_t()> source) { realTime_ = std::move(source); }
    int64_t now_ms() const { return now_ms_; }

    link::RobotState state() const { return state_; }
    const GaitStore& store() const { return store_; }

private:
    struct Session {
        bool helloOk = false;
        int feedbackPeriod_ms = 0; // 0 = no FEEDBACK
        bool mocap = false;
        int64_t lastRx_ms = 0;
        int64_t opened_ms = 0;     // the connection (or its last refusal), robot time
        bool timedOut = false;     // closed for never being admitted
        bool everAdmitted = false; // a HELLO was accepted on it once
        int64_t lastNotConnectedError_ms = -1'000'000;
        int framesBeforeHello = 0; // frames (good or bad) of a connection never admitted
        int64_t lastTx_ms = 0;
        int64_t lastHeartbeat_ms = -1'000'000;
        int64_t lastBadFrameError_ms = -1'000'000;
        int64_t lastUnknownTypeError_ms = -1'000'000;
    };
    struct Refusal {
        HostLink* link = nullptr;
        link::Error error;
        int64_t due_ms = 0;
    };

    void onHello(HostLink* link, const link::Hello& hello);
    /// After the HELLO checks: one host at a time, then HELLO_REPLY.
    void admit(HostLink* link, const link::Hello& hello, bool secondLook);
    void refuse(HostLink* link, link::ErrorCode code, const std::string& text, int64_t delay_ms);
    void handle(HostLink* link, const link::DecodedFrame& frame);
    void onSetRefs(HostLink* link, uint16_t seq, const link::SetRefs& m);
    void onPlay(HostLink* link, uint16_t seq, const link::Play& m);
    void onStop(HostLink* link, uint16_t seq);
    void onEStop(HostLink* link, uint16_t seq);
    void onClearEStop(HostLink* link, uint16_t seq);
    void onSetSetup(HostLink* link, uint16_t seq, const link::SetSetup& m);
    void stepOnce();
    /// Closes connections that were never admitted within helloTimeout_ms.
    void closeSilentConnections();
    /// Counts a frame of a connection that was never admitted; closes it past the limit.
    void countBeforeHello(HostLink* link, Session& session);
    void tripWatchdog();
    void sendFeedback();
    void setState(link::RobotState state);
    void send(HostLink* link, const link::Message& message);
    void sendToActive(const link::Message& message);
    void ack(HostLink* link, uint16_t seq, link::MessageType type);
    void nack(HostLink* link, uint16_t seq, link::MessageType type, link::ErrorCode code);
    link::Status status() const;
    uint16_t flags() const;
    bool moving() const;
    HostLink* active() const { return active_; }

    RobotHardware& robot_;
    AuthGuard& auth_;
    ControllerConfig config_;
    Log log_;
    GaitStore store_;
    GaitPlayer player_;
    robot::LegStateTable legStates_{};
    std::map<HostLink*, Session> sessions_;
    HostLink* active_ = nullptr;
    std::vector<Refusal> refusals_;
    struct DeferredHello {
        HostLink* link = nullptr;
        link::Hello hello;
        int64_t due_ms = 0;
    };
    std::vector<DeferredHello> deferredHellos_;

    int64_t stamp() const { return realTime_ ? std::max(now_ms_, realTime_()) : now_ms_; }

    int64_t now_ms_ = 0;
    std::function<int64_t()> realTime_;
    int64_t lastHostFrame_ms_ = 0; // any valid frame from the active host (watchdog)
    link::RobotState state_ = link::RobotState::Idle;
    bool watchdogTripped_ = false;
    bool clampedSinceFeedback_ = false;
    bool approachSafely_ = false; // the next SET_REFS goes at the safe speed
    std::optional<uint16_t> lastRefSeq_;
    Defences defences_;
};

} // namespace gs::robotd
