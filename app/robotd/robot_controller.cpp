#include "robot_controller.h"

#include "link/transport/link_stats.h"
#include "link/transport/link_text.h"
#include "robot/leg_states.h"

#include <algorithm>
#include <cmath>

namespace gs::robotd {

using namespace gs::link;

namespace {

int32_t roundTo32(double v) {
    if (!std::isfinite(v))
        return 0;
    return static_cast<int32_t>(std::clamp(std::llround(v), -2147483647LL, 2147483647LL));
}

int16_t saturate16(double v) {
    if (!std::isfinite(v))
        return 0;
    return static_cast<int16_t>(std::clamp(std::llround(v), -32768LL, 32767LL));
}

constexpr int64_t kSecondLook_ms = 100;

} // namespace

RobotController::RobotController(RobotHardware& robot, AuthGuard& auth, ControllerConfig config,
                                 Log log)
    : robot_(robot), auth_(auth), config_(std::move(config)), log_(std::move(log)),
      store_(config_.store, log_) {
    legStates_ = robot::makeLegStateTable(robot_.robot());
}

// --- connections ---------------------------------------------------------------------------

void RobotController::linkOpened(HostLink* link) {
    Session s;
    s.lastRx_ms = now_ms_;
    s.opened_ms = now_ms_;
    sessions_[link] = s;
    log_("connection from " + link->name());
}

void RobotController::linkClosed(HostLink* link) {
    std::erase_if(refusals_, [&](const Refusal& r) { return r.link == link; });
    std::erase_if(deferredHellos_, [&](const DeferredHello& d) { return d.link == link; });
    if (sessions_.erase(link) == 0)
        return;
    log_("connection from " + link->name() + " closed");
    if (active_ == link) {
        active_ = nullptr;
        store_.discard("the host disconnected");
        // A moving robot goes to neutral when the watchdog trips (300 ms after the last frame).
    }
}

void RobotController::refuse(HostLink* link, ErrorCode code, const std::string& text,
                             int64_t delay_ms) {
    Session& s = sessions_[link];
    s.helloOk = false;
    if (active_ == link)
        active_ = nullptr;
    log_("refusing " + link->name() + ": " + errorCodeText(code) + ": " + text);
    refusals_.push_back({link, Error{code, text}, now_ms_ + delay_ms});
}

void RobotController::onHello(HostLink* link, const Hello& hello) {
    switch (auth_.check(hello.token, link->peerAddress(), now_ms_)) {
    case AuthGuard::Verdict::Accept:
        break;
    case AuthGuard::Verdict::Reject:
        ++defences_.authRejected;
        refuse(link, ErrorCode::Auth,
               hello.token.empty() ? "this robot requires a token" : "wrong token", 1000);
        return;
    case AuthGuard::Verdict::Locked:
        ++defences_.authLocked;
        refuse(link, ErrorCode::Auth,
               "too many wrong tokens from " + link->peerAddress() +
                   " in the last minute; try later",
               1000);
        return;
    }
    if (hello.protocolVersion != kProtocolVersion) {
        refuse(link, ErrorCode::VersionMismatch,
               "robot speaks protocol " + std::to_string(kProtocolVersion), 0);
        return;
    }
    if (hello.jointCount != kJointCount) {
        refuse(link, ErrorCode::JointCountMismatch,
               "robot has " + std::to_string(kJointCount) + " joints", 0);
        return;
    }
    admit(link, hello, false);
}

void RobotController::admit(HostLink* link, const Hello& hello, bool secondLook) {
    Session& session = sessions_[link];
    if (active_ && active_ != link) {
        const Session& other = sessions_[active_];
        if (stamp() - other.lastRx_ms <= config_.busyWindow_ms) {
            if (!secondLook) {
                // That host may have just closed its connection, the close not yet read: look
                // again in a moment before answering BUSY.
                deferredHellos_.push_back({link, hello, now_ms_ + kSecondLook_ms});
                return;
            }
            refuse(link, ErrorCode::Busy, "another host is connected (" + active_->name() + ")", 0);
            return;
        }
        log_("host " + active_->name() + " silent, replaced by " + link->name());
        HostLink* old = active_;
        sessions_[old].helloOk = false;
        active_ = nullptr;
        old->closeSoon();
    }
    // Accepted: the connection restarts (sequence numbers, upload); the robot does not move.
    link->restartSequence();
    store_.discard("new HELLO");
    lastRefSeq_.reset();
    session.helloOk = true;
    session.everAdmitted = true;
    const int rate = std::min<int>(hello.feedbackRate_hz, config_.maxFeedbackRate_hz);
    session.feedbackPeriod_ms =
        rate > 0 ? std::max(1, static_cast<int>(std::lround(1000.0 / rate))) : 0;
    session.mocap = (hello.capabilities & caps::kMocap) != 0;
    active_ = link;
    lastHostFrame_ms_ = stamp();

    HelloReply reply;
    reply.capabilities = caps::kFeedback | caps::kImu | caps::kUpload | caps::kPlay |
                         caps::kClampReport | caps::kMocap | caps::kSimSetup |
                         (auth_.required() ? caps::kTokenRequired : 0u);
    reply.feedbackRate_hz = static_cast<uint8_t>(rate);
    reply.gaitSlots = static_cast<uint8_t>(store_.gaitSlots());
    reply.maxChunkSize = store_.config().maxChunkSize;
    reply.maxGaitSize = store_.config().maxGaitSize;
    reply.name = config_.robotName.substr(0, kMaxNameSize);
    send(link, reply);
    log_("host \"" + hello.name + "\" connected from " + link->name() + ", FEEDBACK at " +
         std::to_string(rate) + " Hz" + (session.mocap ? " with MOCAP" : ""));
    send(link, status());
}

// --- frames ----------------------------------------------------------------------------------

void RobotController::frame(HostLink* link, const DecodedFrame& f) {
    auto it = sessions_.find(link);
    if (it == sessions_.end())
        return;
    Session& session = it->second;
    session.lastRx_ms = stamp();
    const MessageType type = messageType(f.message);
    if (type == MessageType::EStop) { // honoured always, even before a HELLO
        onEStop(link, f.seq);
        return;
    }
    if (type == MessageType::Hello) {
        onHello(link, std::get<Hello>(f.message));
        return;
    }
    if (!session.helloOk || link != active_) {
        // At most one such ERROR a second: a client flooding frames before HELLO must not
        // make the daemon write as much as it reads.
        countBeforeHello(link, session);
        if (now_ms_ - session.lastNotConnectedError_ms >= 1000) {
            session.lastNotConnectedError_ms = now_ms_;
            send(link, Error{ErrorCode::NotConnected, "send HELLO first"});
        } else {
            ++defences_.errorsSuppressed;
        }
        return;
    }
    lastHostFrame_ms_ = stamp();
    handle(link, f);
}

void RobotController::handle(HostLink* link, const DecodedFrame& f) {
    std::visit(
        [&](const auto& m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, SetRefs>) {
                onSetRefs(link, f.seq, m);
            } else if constexpr (std::is_same_v<T, Play>) {
                onPlay(link, f.seq, m);
            } else if constexpr (std::is_same_v<T, Stop>) {
                onStop(link, f.seq);
            } else if constexpr (std::is_same_v<T, ClearEStop>) {
                onClearEStop(link, f.seq);
            } else if constexpr (std::is_same_v<T, SetSetup>) {
                onSetSetup(link, f.seq, m);
            } else if constexpr (std::is_same_v<T, StatusRequest>) {
                send(link, status());
            } else if constexpr (std::is_same_v<T, UploadBegin>) {
                send(link, store_.begin(m, player_.slot(), stamp()));
            } else if constexpr (std::is_same_v<T, UploadChunk>) {
                send(link, store_.chunk(m, stamp()));
            } else if constexpr (std::is_same_v<T, UploadEnd>) {
                send(link, store_.end(m));
            } else if constexpr (std::is_same_v<T, UploadAbort>) {
                send(link, store_.abort(m));
            } else if constexpr (std::is_same_v<T, Error>) {
                log_("host error: " + errorCodeText(m.code) +
                     (m.text.empty() ? "" : ": " + m.text));
            } else if constexpr (std::is_same_v<T, Heartbeat>) {
                // keeps the watchdog fed
            } else {
                // A robot-to-host message sent to the robot.
                nack(link, f.seq, T::kType, ErrorCode::BadState);
            }
        },
        f.message);
}

void RobotController::decodeErrors(HostLink* link, bool badFrames, bool unknownTypes) {
    auto it = sessions_.find(link);
    if (it == sessions_.end())
        return;
    if (!it->second.helloOk) {
        countBeforeHello(link, it->second);
        return;
    }
    Session& s = it->second;
    if (badFrames && now_ms_ - s.lastBadFrameError_ms >= 1000) {
        s.lastBadFrameError_ms = now_ms_;
        send(link, Error{ErrorCode::BadPayload, "could not decode a frame (CRC or layout)"});
    }
    if (unknownTypes && now_ms_ - s.lastUnknownTypeError_ms >= 1000) {
        s.lastUnknownTypeError_ms = now_ms_;
        send(link, Error{ErrorCode::UnknownType, "a frame of a type this robot does not know"});
    }
}

void RobotController::onSetRefs(HostLink* link, uint16_t seq, const SetRefs& m) {
    if (state_ == RobotState::EStopped) {
        nack(link, seq, MessageType::SetRefs, ErrorCode::EStopActive);
        return;
    }
    if (state_ == RobotState::Playing) {
        nack(link, seq, MessageType::SetRefs, ErrorCode::BadState);
        return;
    }
    if (lastRefSeq_ && !seqNewer(seq, *lastRefSeq_))
        return; // late: never undo a newer reference
    const robot::RobotDescription& r = robot_.robot();
    robot::JointArray refs{};
    RefClamped report;
    report.refSeq = seq;
    for (int j = 0; j < kJointCount; ++j) {
        const robot::JointRange& range = r.range_deg[static_cast<size_t>(j % robot::kJointsPerLeg)];
        const double wanted = degFromCentideg(m.refs_cdeg[j]);
        const double applied = std::clamp(wanted, range.min_deg, range.max_deg);
        if (applied != wanted)
            report.clampedMask |= 1u << j;
        refs[j] = applied;
        report.applied_cdeg[j] = centidegFromDeg(applied);
    }
    if (report.clampedMask) {
        clampedSinceFeedback_ = true;
        send(link, report);
    }
    const bool safe = approachSafely_ || state_ == RobotState::Watchdog;
    robot_.command(refs, safe);
    approachSafely_ = false;
    watchdogTripped_ = false;
    lastRefSeq_ = seq;
    setState(RobotState::Streaming);
}

void RobotController::onPlay(HostLink* link, uint16_t seq, const Play& m) {
    if (state_ == RobotState::EStopped) {
        nack(link, seq, MessageType::Play, ErrorCode::EStopActive);
        return;
    }
    if (m.slot >= store_.gaitSlots()) {
        nack(link, seq, MessageType::Play, ErrorCode::BadSlot);
        return;
    }
    const StoredGait* stored = store_.slot(m.slot);
    if (!stored) {
        nack(link, seq, MessageType::Play, ErrorCode::SlotEmpty);
        return;
    }
    player_.start(stored->gait, m.slot, m.cycles, now_ms_, legStates_);
    approachSafely_ = false;
    watchdogTripped_ = false;
    log_("playing slot " + std::to_string(m.slot) + " (\"" + stored->gait.name + "\"), " +
         (m.cycles ? std::to_string(m.cycles) + " cycles" : std::string("until STOP")));
    setState(RobotState::Playing);
    ack(link, seq, MessageType::Play);
}

void RobotController::onStop(HostLink* link, uint16_t seq) {
    player_.stop();
    if (state_ != RobotState::EStopped) {
        robot::JointArray neutral{};
        robot_.command(neutral, true);
        setState(RobotState::Idle);
    }
    ack(link, seq, MessageType::Stop);
}

void RobotController::onEStop(HostLink* link, uint16_t seq) {
    robot_.holdPresentPose(); // first, before anything else
    player_.stop();
    store_.discard("ESTOP");
    if (state_ != RobotState::EStopped)
        log_("ESTOP: holding the present pose");
    setState(RobotState::EStopped);
    ack(link, seq, MessageType::EStop);
}

void RobotController::onClearEStop(HostLink* link, uint16_t seq) {
    if (state_ == RobotState::EStopped) {
        approachSafely_ = true;
        setState(RobotState::Idle);
        log_("ESTOP cleared");
    }
    ack(link, seq, MessageType::ClearEStop);
}

void RobotController::onSetSetup(HostLink* link, uint16_t seq, const SetSetup& m) {
    if (state_ == RobotState::EStopped) {
        nack(link, seq, MessageType::SetSetup, ErrorCode::EStopActive);
        return;
    }
    if (state_ == RobotState::Streaming || state_ == RobotState::Playing) {
        nack(link, seq, MessageType::SetSetup, ErrorCode::BadState);
        return;
    }
    if (m.setup != SimSetup::Floor && m.setup != SimSetup::Stand) {
        nack(link, seq, MessageType::SetSetup, ErrorCode::BadPayload);
        return;
    }
    const sim::Setup setup = m.setup == SimSetup::Stand ? sim::Setup::Stand : sim::Setup::Floor;
    robot_.setSetup(setup);
    watchdogTripped_ = false;
    approachSafely_ = false;
    log_(std::string("setup: ") + (setup == sim::Setup::Stand ? "stand" : "floor") +
         ", at rest in the neutral pose");
    setState(RobotState::Idle);
    ack(link, seq, MessageType::SetSetup);
}

// --- the clock ---------------------------------------------------------------------------------

bool RobotController::moving() const {
    return state_ == RobotState::Streaming || state_ == RobotState::Playing;
}

void RobotController::advanceTo(int64_t robotTime_ms) {
    while (now_ms_ < robotTime_ms)
        stepOnce();
}

void RobotController::stepOnce() {
    ++now_ms_;
    if (state_ == RobotState::Playing) {
        if (auto refs = player_.update(now_ms_))
            robot_.command(*refs, false);
        if (!player_.playing()) {
            log_("gait finished its cycles; holding the last pose");
            setState(RobotState::Idle);
        }
    }
    robot_.step();
    if (robot_.blewUp()) {
        log_("the simulation became unstable: robot reset to rest in the neutral pose");
        robot_.recover();
        player_.stop();
        // An ESTOP stays latched through the reset: motion is refused until CLEAR_ESTOP.
        if (state_ != RobotState::EStopped)
            setState(RobotState::Idle);
        sendToActive(Error{ErrorCode::Internal, "simulation unstable; robot reset to neutral"});
    }
    if (moving() && now_ms_ - lastHostFrame_ms_ > config_.watchdog_ms)
        tripWatchdog();
    store_.tick(now_ms_);

    for (size_t i = 0; i < deferredHellos_.size();) {
        if (deferredHellos_[i].due_ms > now_ms_) {
            ++i;
            continue;
        }
        const DeferredHello d = deferredHellos_[i];
        deferredHellos_.erase(deferredHellos_.begin() + static_cast<long>(i));
        if (sessions_.count(d.link))
            admit(d.link, d.hello, true);
    }
    for (size_t i = 0; i < refusals_.size();) {
        if (refusals_[i].due_ms > now_ms_) {
            ++i;
            continue;
        }
        const Refusal r = refusals_[i];
        refusals_.erase(refusals_.begin() + static_cast<long>(i));
        send(r.link, r.error);
        r.link->closeSoon();
        Session fresh; // a serial line stays open: the next HELLO starts again
        fresh.lastRx_ms = now_ms_;
        fresh.opened_ms = now_ms_;
        sessions_[r.link] = fresh;
    }
    if (now_ms_ % 100 == 0)
        closeSilentConnections();

    if (!active_)
        return;
    Session& s = sessions_[active_];
    if (s.feedbackPeriod_ms > 0 && now_ms_ % s.feedbackPeriod_ms == 0)
        sendFeedback();
    if (now_ms_ - s.lastTx_ms >= config_.heartbeatPeriod_ms &&
        now_ms_ - s.lastHeartbeat_ms >= config_.heartbeatPeriod_ms) {
        s.lastHeartbeat_ms = now_ms_;
        sendToActive(Heartbeat{static_cast<uint32_t>(now_ms_)});
    }
    if (now_ms_ % 1000 == 0)
        sendToActive(status());
}

void RobotController::closeSilentConnections() {
    for (auto& [link, s] : sessions_) {
        if (s.helloOk || s.everAdmitted || s.timedOut ||
            now_ms_ - s.opened_ms < config_.helloTimeout_ms || link->peerAddress() == "pty")
            continue; // (a serial line stays open; it is the owner's cable)
        const bool pending =
            std::any_of(refusals_.begin(), refusals_.end(),
                        [link = link](const Refusal& r) { return r.link == link; }) ||
            std::any_of(deferredHellos_.begin(), deferredHellos_.end(),
                        [link = link](const DeferredHello& d) { return d.link == link; });
        if (pending)
            continue;
        s.timedOut = true;
        ++defences_.helloTimeouts;
        log_("closing " + link->name() + ": no HELLO accepted within " +
             std::to_string(config_.helloTimeout_ms) + " ms");
        send(link, Error{ErrorCode::NotConnected, "no HELLO in time; closing"});
        link->closeSoon();
    }
}

void RobotController::countBeforeHello(HostLink* link, Session& s) {
    // A host sends HELLO first; one that sends this much else before it is flooding, and each
    // of its frames costs the daemon time the owner's stream needs.
    constexpr int kMaxFramesBeforeHello = 64;
    if (s.everAdmitted || s.timedOut || link->peerAddress() == "pty" ||
        ++s.framesBeforeHello <= kMaxFramesBeforeHello)
        return;
    s.timedOut = true;
    ++defences_.floodsClosed;
    if (defences_.floodsClosed <= 3 || defences_.floodsClosed % 1000 == 0)
        log_("closing " + link->name() + ": " + std::to_string(kMaxFramesBeforeHello) +
             " frames without a HELLO (" + std::to_string(defences_.floodsClosed) +
             " such connections so far)");
    link->closeSoon();
}

void RobotController::outgoingOverflow(HostLink* link, int64_t pending_bytes) {
    ++defences_.overflows;
    log_("dropping " + link->name() + ": " + std::to_string(pending_bytes) +
         " bytes of output it does not read");
}

void RobotController::tripWatchdog() {
    player_.stop();
    robot::JointArray neutral{};
    robot_.command(neutral, true);
    watchdogTripped_ = true;
    log_("watchdog: nothing from the host for " + std::to_string(config_.watchdog_ms) +
         " ms; going to neutral");
    store_.discard("watchdog");
    setState(RobotState::Watchdog);
    sendToActive(Error{ErrorCode::WatchdogTimeout, "no frame for " +
                                                       std::to_string(config_.watchdog_ms) +
                                                       " ms: robot went to neutral"});
}

void RobotController::sendFeedback() {
    const RobotSample s = robot_.sample();
    Feedback fb;
    fb.robotTime_ms = static_cast<uint32_t>(now_ms_);
    fb.refSeq = lastRefSeq_.value_or(0);
    for (int j = 0; j < kJointCount; ++j)
        fb.angles_cdeg[j] = centidegFromDeg(s.q_deg[j]);
    fb.acc_cm_s2 = {saturate16(s.accX * 100.0), saturate16(s.accY * 100.0)};
    for (int i = 0; i < 3; ++i)
        fb.gyro_ddeg_s[i] = saturate16(s.gyro_deg_s[i] * 10.0);
    fb.flags = flags();
    clampedSinceFeedback_ = false;
    sendToActive(fb);
    if (!sessions_[active_].mocap)
        return;
    Mocap mocap;
    mocap.robotTime_ms = fb.robotTime_ms;
    for (int leg = 0; leg < robot::kLegs; ++leg)
        for (int k = 0; k < 3; ++k)
            mocap.feet_um[leg * 3 + k] = roundTo32(s.foot_trunk_m[leg][k] * 1e6);
    for (int k = 0; k < 3; ++k)
        mocap.trunk_um[k] = roundTo32(s.trunk_m[k] * 1e6);
    mocap.rpy_mdeg = {roundTo32(s.roll_deg * 1000.0), roundTo32(s.pitch_deg * 1000.0),
                      roundTo32(s.yaw_deg * 1000.0)};
    sendToActive(mocap);
}

// --- output ------------------------------------------------------------------------------------

void RobotController::setState(RobotState state) {
    if (state == state_)
        return;
    state_ = state;
    sendToActive(status());
}

uint16_t RobotController::flags() const {
    uint16_t f = 0;
    if (state_ == RobotState::EStopped)
        f |= flags::kEStop;
    if (watchdogTripped_)
        f |= flags::kWatchdog;
    if (state_ == RobotState::Playing)
        f |= flags::kPlaying;
    if (state_ == RobotState::Streaming)
        f |= flags::kStreaming;
    if (clampedSinceFeedback_)
        f |= flags::kRefClamped;
    if (store_.uploading())
        f |= flags::kUploading;
    return f;
}

Status RobotController::status() const {
    Status s;
    s.robotTime_ms = static_cast<uint32_t>(now_ms_);
    s.state = state_;
    s.flags = flags();
    s.battery_mv = 0; // not measured
    s.validSlots = store_.validMask();
    s.playingSlot = player_.playing() ? static_cast<uint8_t>(player_.slot()) : 0xFF;
    s.cyclesDone = player_.cyclesDone();
    return s;
}

void RobotController::send(HostLink* link, const Message& message) {
    auto it = sessions_.find(link);
    if (it != sessions_.end())
        it->second.lastTx_ms = now_ms_;
    link->send(message);
}

void RobotController::sendToActive(const Message& message) {
    if (active_)
        send(active_, message);
}

void RobotController::ack(HostLink* link, uint16_t seq, MessageType type) {
    send(link, Ack{seq, type});
}

void RobotController::nack(HostLink* link, uint16_t seq, MessageType type, ErrorCode code) {
    send(link, Nack{seq, type, code});
}

} // namespace gs::robotd
