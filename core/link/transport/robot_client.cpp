#include "link/transport/robot_client.h"

#include "link/frame.h"
#include "link/transport/link_text.h"

#include <algorithm>
#include <cmath>

namespace gs::link {

namespace {
constexpr size_t kSentRefsKept = 4096;
constexpr int kHousekeepingPeriod_ms = 10;

QString q(const std::string& s) {
    return QString::fromStdString(s);
}
} // namespace

RobotClient::RobotClient(std::unique_ptr<Transport> transport, QObject* parent)
    : RobotClient(std::move(transport), Options{}, parent) {}

RobotClient::RobotClient(std::unique_ptr<Transport> transport, Options options, QObject* parent)
    : QObject(parent), transport_(std::move(transport)), options_(std::move(options)),
      sentRefs_(kSentRefsKept) {
    clock_.start();
    transport_->setParent(nullptr);
    connect(transport_.get(), &Transport::opened, this, &RobotClient::onOpened);
    connect(transport_.get(), &Transport::bytesReceived, this, &RobotClient::onBytes);
    connect(transport_.get(), &Transport::closed, this, &RobotClient::onTransportClosed);
    connect(transport_.get(), &Transport::errorOccurred, this, [this](const QString& message) {
        if (closing_)
            return;
        lastTransportError_ = message;
        Q_EMIT errorOccurred(message);
    });
    tick_.setSingleShot(true);
    tick_.setTimerType(Qt::PreciseTimer);
    connect(&tick_, &QTimer::timeout, this, &RobotClient::onTick);
    housekeeping_.setInterval(kHousekeepingPeriod_ms);
    connect(&housekeeping_, &QTimer::timeout, this, &RobotClient::onHousekeeping);
    helloTimer_.setSingleShot(true);
    connect(&helloTimer_, &QTimer::timeout, this, [this] {
        endLink(QString("no HELLO_REPLY from %1 within %2 s")
                    .arg(endpoint())
                    .arg(options_.helloTimeout_ms / 1000.0));
    });
    uploadTimer_.setSingleShot(true);
    connect(&uploadTimer_, &QTimer::timeout, this,
            [this] { handleUploadStep(upload_.onTimeout(now_ms())); });
    stats_.nominalPeriod_ms = options_.controlPeriod_ms;
}

RobotClient::~RobotClient() {
    closing_ = true;
    disconnect(transport_.get(), nullptr, this, nullptr);
    transport_->close();
}

QString RobotClient::endpoint() const {
    return transport_->description();
}

void RobotClient::connectToRobot() {
    if (state_ != State::Disconnected)
        return;
    closing_ = false;
    lastTransportError_.clear();
    state_ = State::Opening;
    helloTimer_.start(options_.helloTimeout_ms);
    transport_->open();
}

void RobotClient::onOpened() {
    if (state_ != State::Opening)
        return;
    state_ = State::Handshaking;
    seq_ = 0;
    decoder_.reset();
    robotSeq_.restart();
    lastRx_ms_ = now_ms();
    housekeeping_.start();
    Hello hello;
    hello.capabilities = caps::kFeedback | caps::kImu | caps::kUpload | caps::kPlay |
                         caps::kClampReport | caps::kSimSetup |
                         (options_.requestMocap ? caps::kMocap : 0u);
    hello.feedbackRate_hz = static_cast<uint8_t>(std::clamp(options_.feedbackRate_hz, 0, 255));
    hello.name = options_.hostName.toStdString().substr(0, kMaxNameSize);
    hello.token = options_.token.toStdString();
    if (hello.token.size() > kMaxTokenSize) {
        endLink(QString("the token is %1 bytes, at most %2 allowed")
                    .arg(hello.token.size())
                    .arg(kMaxTokenSize));
        return;
    }
    sendMessage(hello);
}

void RobotClient::disconnectFromRobot() {
    endLink(QString());
}

void RobotClient::endLink(const QString& reason) {
    if (state_ == State::Disconnected)
        return;
    state_ = State::Disconnected;
    tick_.stop();
    housekeeping_.stop();
    helloTimer_.stop();
    uploadTimer_.stop();
    streaming_ = false;
    scheduleActive_ = false;
    const std::string why = reason.isEmpty() ? "disconnected" : reason.toStdString();
    for (const auto& outcome : commands_.failAll(why))
        finishCommand(outcome);
    if (upload_.active()) {
        const UploadMachine::Step step = upload_.abort(why);
        Q_EMIT uploadFinished(false, q(step.message));
    }
    closing_ = true;
    transport_->close();
    if (!reason.isEmpty())
        Q_EMIT errorOccurred(reason);
    Q_EMIT disconnected(reason);
}

void RobotClient::onTransportClosed() {
    if (closing_ || state_ == State::Disconnected)
        return;
    // The transport's own words say why (e.g. "tcp://...: Connection refused").
    const QString why =
        lastTransportError_.isEmpty() ? QString() : " (" + lastTransportError_ + ")";
    endLink(state_ == State::Opening ? QString("cannot connect to %1%2").arg(endpoint(), why)
                                     : QString("%1 closed the connection").arg(endpoint()));
}

uint16_t RobotClient::sendMessage(const Message& message) {
    const uint16_t seq = seq_++;
    const std::vector<uint8_t> frame = encode(message, seq);
    stats_.bytesSent += frame.size();
    transport_->write(QByteArray(reinterpret_cast<const char*>(frame.data()),
                                 static_cast<qsizetype>(frame.size())));
    return seq;
}

// --- receiving ---------------------------------------------------------------------------

void RobotClient::onBytes(const QByteArray& bytes) {
    stats_.bytesReceived += static_cast<uint64_t>(bytes.size());
    decoder_.feed(reinterpret_cast<const uint8_t*>(bytes.constData()),
                  static_cast<size_t>(bytes.size()), now_ms());
    drainFrames();
}

void RobotClient::drainFrames() {
    while (auto frame = decoder_.next()) {
        if (state_ == State::Disconnected)
            return;
        lastRx_ms_ = now_ms();
        ++stats_.framesReceived;
        robotSeq_.add(frame->seq);
        Q_EMIT frameReceived(*frame);
        if (state_ == State::Handshaking)
            handleHandshake(*frame);
        else if (state_ == State::Connected)
            handleFrame(*frame);
    }
}

void RobotClient::handleHandshake(const DecodedFrame& frame) {
    if (const auto* error = std::get_if<Error>(&frame.message)) {
        QString text = QString("robot %1 refused the connection: %2")
                           .arg(endpoint(), q(errorCodeText(error->code)));
        if (!error->text.empty())
            text += QString(": \"%1\"").arg(q(error->text));
        Q_EMIT robotError(error->code, q(error->text));
        endLink(text);
        return;
    }
    const auto* reply = std::get_if<HelloReply>(&frame.message);
    if (!reply)
        return; // e.g. stale FEEDBACK of an earlier session on a serial line
    if (reply->protocolVersion != kProtocolVersion || reply->jointCount != kJointCount) {
        endLink(QString("robot %1 speaks protocol %2 with %3 joints; this host speaks %4 with %5")
                    .arg(endpoint())
                    .arg(reply->protocolVersion)
                    .arg(reply->jointCount)
                    .arg(kProtocolVersion)
                    .arg(kJointCount));
        return;
    }
    helloTimer_.stop();
    reply_ = *reply;
    state_ = State::Connected;
    robotSeq_.restart();
    robotSeq_.add(frame.seq);
    tickBase_ms_ = now_exact_ms();
    tickIndex_ = 0;
    scheduleTick();
    housekeeping_.start();
    Q_EMIT connected(reply_);
}

void RobotClient::handleFrame(const DecodedFrame& frame) {
    const double now = now_exact_ms();
    std::visit(
        [&](const auto& m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, Feedback>) {
                ++stats_.feedbackFrames;
                if (lastFeedback_ms_ >= 0)
                    stats_.feedbackInterval_ms.add(now - lastFeedback_ms_);
                if (firstFeedback_ms_ < 0)
                    firstFeedback_ms_ = now;
                lastFeedback_ms_ = now;
                SentRefs& sent = sentRefs_[m.refSeq % kSentRefsKept];
                if (sent.valid && sent.seq == m.refSeq && !sent.seenInFeedback) {
                    sent.seenInFeedback = true;
                    refLatency_ms_.add(now - sent.sentAt_ms);
                }
                Q_EMIT feedbackReceived(m);
            } else if constexpr (std::is_same_v<T, Mocap>) {
                Q_EMIT mocapReceived(m);
            } else if constexpr (std::is_same_v<T, Status>) {
                if (statusRequestedAt_ms_ >= 0) {
                    stats_.rtt_ms.add(now - statusRequestedAt_ms_);
                    statusRequestedAt_ms_ = -1;
                }
                Q_EMIT statusReceived(m);
            } else if constexpr (std::is_same_v<T, RefClamped>) {
                Q_EMIT refClamped(m);
            } else if constexpr (std::is_same_v<T, Ack>) {
                if (auto outcome = commands_.onAck(m, now_ms()))
                    finishCommand(*outcome);
            } else if constexpr (std::is_same_v<T, Nack>) {
                if (auto outcome = commands_.onNack(m, now_ms()))
                    finishCommand(*outcome);
            } else if constexpr (std::is_same_v<T, UploadAck>) {
                if (upload_.active()) {
                    const int before = upload_.chunksDone();
                    const UploadMachine::Step step = upload_.onAck(m, now_ms());
                    if (upload_.chunksDone() != before)
                        Q_EMIT uploadProgress(upload_.chunksDone(), upload_.chunkCount());
                    handleUploadStep(step);
                }
            } else if constexpr (std::is_same_v<T, Error>) {
                QString text = QString("robot error: %1").arg(q(errorCodeText(m.code)));
                if (!m.text.empty())
                    text += QString(": \"%1\"").arg(q(m.text));
                Q_EMIT robotError(m.code, q(m.text));
                Q_EMIT errorOccurred(text);
            }
        },
        frame.message);
}

// --- sending: the control period ---------------------------------------------------------

void RobotClient::scheduleTick() {
    const double period = options_.controlPeriod_ms;
    double due = tickBase_ms_ + static_cast<double>(tickIndex_ + 1) * period;
    const double now = now_exact_ms();
    if (now - due > 5 * period) {
        // The event loop stalled: start a new cadence rather than sending a burst.
        tickBase_ms_ = now;
        tickIndex_ = 0;
        due = now + period;
    }
    tick_.start(static_cast<int>(std::max(0.0, std::ceil(due - now))));
}

void RobotClient::onTick() {
    if (state_ != State::Connected)
        return;
    // A PreciseTimer fires within 1 ms of its time, possibly early: wait for the exact time.
    const double due =
        tickBase_ms_ + static_cast<double>(tickIndex_ + 1) * options_.controlPeriod_ms;
    if (now_exact_ms() + 0.05 < due) {
        tick_.start(0);
        return;
    }
    ++tickIndex_;
    if (streaming_) {
        sendStreamFrame();
    } else if (keepAlive_) {
        sendMessage(Heartbeat{static_cast<uint32_t>(now_ms())});
    }
    scheduleTick();
}

void RobotClient::sendStreamFrame() {
    int step = -1;
    if (scheduleActive_) {
        if (scheduleNext_ < schedule_.size()) {
            step = static_cast<int>(scheduleNext_);
            refs_ = schedule_[scheduleNext_++];
        } else {
            scheduleActive_ = false;
            Q_EMIT scheduleFinished();
            if (!streaming_ || state_ != State::Connected)
                return;
        }
    }
    const double now = now_exact_ms();
    const uint16_t seq = sendMessage(SetRefs{refs_});
    SentRefs& sent = sentRefs_[seq % kSentRefsKept];
    sent = SentRefs{seq, true, false, now, refs_};
    ++stats_.refsSent;
    if (lastStreamSend_ms_ >= 0) {
        const double interval = now - lastStreamSend_ms_;
        stats_.refInterval_ms.add(interval);
        stats_.maxRefDeviation_ms =
            std::max(stats_.maxRefDeviation_ms, std::abs(interval - options_.controlPeriod_ms));
    }
    lastStreamSend_ms_ = now;
    Q_EMIT referencesSent(seq, refs_, step);
}

void RobotClient::setReferences(const JointCentideg& refs) {
    refs_ = refs;
    scheduleActive_ = false;
    if (!streaming_)
        lastStreamSend_ms_ = -1;
    streaming_ = true;
}

void RobotClient::playSchedule(std::vector<JointCentideg> steps) {
    if (state_ != State::Connected || steps.empty())
        return;
    schedule_ = std::move(steps);
    scheduleNext_ = 0;
    scheduleActive_ = true;
    streaming_ = true;
    lastStreamSend_ms_ = -1;
    // The first step goes out now and the cadence restarts from it.
    tick_.stop();
    tickBase_ms_ = now_exact_ms();
    tickIndex_ = 0;
    sendStreamFrame();
    scheduleTick();
}

void RobotClient::stopStreaming() {
    streaming_ = false;
    scheduleActive_ = false;
    lastStreamSend_ms_ = -1;
}

std::optional<JointCentideg> RobotClient::sentReferences(uint16_t seq) const {
    const SentRefs& sent = sentRefs_[seq % kSentRefsKept];
    if (!sent.valid || sent.seq != seq)
        return std::nullopt;
    return sent.refs;
}

// --- commands ----------------------------------------------------------------------------

uint16_t RobotClient::command(const Message& message) {
    const uint16_t seq = sendMessage(message);
    commands_.sent(seq, message, now_ms());
    return seq;
}

uint16_t RobotClient::stop() {
    stopStreaming();
    return command(Stop{});
}

uint16_t RobotClient::estop() {
    stopStreaming();
    return command(EStop{});
}

uint16_t RobotClient::clearEstop() {
    return command(ClearEStop{});
}

uint16_t RobotClient::play(uint8_t slot, uint16_t cycles) {
    stopStreaming();
    return command(Play{slot, cycles});
}

uint16_t RobotClient::setSetup(SimSetup setup) {
    return command(SetSetup{setup});
}

void RobotClient::requestStatus() {
    if (statusRequestedAt_ms_ < 0)
        statusRequestedAt_ms_ = now_exact_ms();
    sendMessage(StatusRequest{});
}

void RobotClient::finishCommand(const CommandTracker::Outcome& outcome) {
    if (outcome.rtt_ms >= 0)
        stats_.rtt_ms.add(outcome.rtt_ms);
    if (!outcome.ok && state_ == State::Connected)
        Q_EMIT errorOccurred(q(outcome.message));
    Q_EMIT commandFinished(outcome.id, outcome.type, outcome.ok, q(outcome.message));
}

void RobotClient::onHousekeeping() {
    if (state_ == State::Disconnected)
        return;
    const int64_t now = now_ms();
    if (decoder_.poll(now))
        drainFrames();
    if (state_ != State::Connected)
        return;
    if (now - lastRx_ms_ > options_.linkTimeout_ms) {
        endLink(QString("link to %1 lost: no frame from the robot for %2 s")
                    .arg(endpoint())
                    .arg((now - lastRx_ms_) / 1000.0, 0, 'f', 1));
        return;
    }
    if (statusRequestedAt_ms_ >= 0 && now_exact_ms() - statusRequestedAt_ms_ > 2000)
        statusRequestedAt_ms_ = -1;
    CommandTracker::Due due = commands_.onTick(now, options_.ackTimeout_ms, options_.maxResends);
    for (const auto& resend : due.resend)
        commands_.resent(resend.id, sendMessage(resend.message), now);
    for (const auto& outcome : due.failed)
        finishCommand(outcome);
}

// --- upload ------------------------------------------------------------------------------

void RobotClient::uploadGait(uint8_t slot, const QByteArray& bytes) {
    if (state_ != State::Connected) {
        Q_EMIT uploadFinished(false, "upload failed: not connected to a robot");
        return;
    }
    if (upload_.active()) {
        Q_EMIT uploadFinished(false, "upload refused: another upload is in progress");
        return;
    }
    if (!robotHas(caps::kUpload)) {
        Q_EMIT uploadFinished(false, "upload refused: the robot does not take uploads");
        return;
    }
    if (slot >= reply_.gaitSlots) {
        Q_EMIT uploadFinished(false, QString("upload refused: slot %1, the robot has slots 0..%2")
                                         .arg(slot)
                                         .arg(int(reply_.gaitSlots) - 1));
        return;
    }
    UploadMachine::Config config;
    config.maxChunkSize = reply_.maxChunkSize;
    config.maxGaitSize = reply_.maxGaitSize;
    config.ackTimeout_ms = options_.ackTimeout_ms;
    config.maxResends = options_.maxResends;
    std::vector<uint8_t> data(bytes.begin(), bytes.end());
    handleUploadStep(upload_.start(slot, std::move(data), config, now_ms()));
}

void RobotClient::abortUpload() {
    handleUploadStep(upload_.abort("cancelled by the host"));
}

void RobotClient::handleUploadStep(const UploadMachine::Step& step) {
    if (step.send) {
        const Message& frame = *step.send;
        sendMessage(frame);
    }
    if (step.finished) {
        uploadTimer_.stop();
        Q_EMIT uploadFinished(step.ok, q(step.message));
        return;
    }
    if (const auto deadline = upload_.deadline())
        uploadTimer_.start(static_cast<int>(std::max<int64_t>(0, *deadline - now_ms())));
}

// --- statistics --------------------------------------------------------------------------

LinkStatistics RobotClient::statistics() const {
    LinkStatistics s = stats_;
    s.framesLost = robotSeq_.lost();
    s.framesOld = robotSeq_.old();
    const FrameDecoder::Stats d = decoder_.stats();
    s.decoder = d;
    s.resyncs = decoder_.resyncs();
    s.decoder.bytesFed -= decoderBase_.bytesFed;
    s.decoder.framesOk -= decoderBase_.framesOk;
    s.decoder.crcErrors -= decoderBase_.crcErrors;
    s.decoder.lengthErrors -= decoderBase_.lengthErrors;
    s.decoder.payloadErrors -= decoderBase_.payloadErrors;
    s.decoder.unknownTypes -= decoderBase_.unknownTypes;
    s.decoder.bytesSkipped -= decoderBase_.bytesSkipped;
    s.decoder.framesDropped -= decoderBase_.framesDropped;
    if (s.feedbackFrames > 1 && lastFeedback_ms_ > firstFeedback_ms_)
        s.feedbackRate_hz = static_cast<double>(s.feedbackFrames - 1) /
                            ((lastFeedback_ms_ - firstFeedback_ms_) / 1000.0);
    return s;
}

void RobotClient::resetStatistics() {
    stats_ = LinkStatistics{};
    stats_.nominalPeriod_ms = options_.controlPeriod_ms;
    decoderBase_ = decoder_.stats();
    firstFeedback_ms_ = lastFeedback_ms_ = -1;
    lastStreamSend_ms_ = -1;
    refLatency_ms_.clear();
    robotSeq_ = SequenceGapCounter{};
}

} // namespace gs::link
