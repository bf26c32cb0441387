#pragma once
// The host side of the Ragno link protocol (docs/robot-protocol.md) over a Transport, for the
// studio (connect to the signals) and the CLI (run a QCoreApplication event loop).
//
// - connectToRobot(): opens the transport and does the HELLO handshake (version, joint count,
//   token, FEEDBACK rate, MOCAP); connected() or disconnected(reason) follows.
// - Every control period (Tp = 100 ms) it sends SET_REFS while streaming, HEARTBEAT otherwise
//   (the robot's watchdog wants a frame at least every 300 ms). The period is kept against an
//   absolute clock (no drift); the send intervals are measured (jitter in statistics()).
// - FEEDBACK, MOCAP, STATUS, REF_CLAMPED and robot ERRORs come out as signals; the link is lost
//   after 1 s without any frame from the robot.
// - Commands (STOP, ESTOP, PLAY, ...) are matched to their ACK/NACK and resent when the answer is
//   late; commandFinished() reports each outcome in words.
// - uploadGait(): chunked upload with one UPLOAD_ACK per frame, resends on timeout, abort after
//   the last resend; success means the robot verified size and CRC-32 of the whole gait.
#include "link/transport/command_tracker.h"
#include "link/transport/link_stats.h"
#include "link/transport/resyncing_decoder.h"
#include "link/transport/transport.h"
#include "link/transport/upload_machine.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace gs::link {

class RobotClient : public QObject {
    Q_OBJECT
public:
    struct Options {
        QString hostName = QStringLiteral("gaitstudio 0.1");
        QByteArray token;          // empty = none
        int feedbackRate_hz = 10;  // requested; the robot may offer less
        bool requestMocap = false; // ask for MOCAP frames (robots with caps::kMocap)
        int helloTimeout_ms = 3000;
        int linkTimeout_ms = 1000; // nothing from the robot for this long: link lost
        int controlPeriod_ms = 100;
        int ackTimeout_ms = 500; // commands and upload frames
        int maxResends = 3;
    };
    enum class State { Disconnected, Opening, Handshaking, Connected };

    explicit RobotClient(std::unique_ptr<Transport> transport, QObject* parent = nullptr);
    RobotClient(std::unique_ptr<Transport> transport, Options options, QObject* parent = nullptr);
    ~RobotClient() override;

    void connectToRobot();
    /// Closes the link (no STOP is sent: the robot's watchdog takes it to neutral if it moves).
    void disconnectFromRobot();
    State state() const { return state_; }
    bool isConnected() const { return state_ == State::Connected; }
    const HelloReply& robotInfo() const { return reply_; }
    bool robotHas(uint32_t capability) const { return (reply_.capabilities & capability) != 0; }
    QString endpoint() const;
    const Options& options() const { return options_; }

    // --- streaming -----------------------------------------------------------------------
    /// Streams `refs` (held) from the next control period on.
    void setReferences(const JointCentideg& refs);
    /// Streams steps[k] in control period k, the first at once; then holds the last step and
    /// emits scheduleFinished() one period after sending it.
    void playSchedule(std::vector<JointCentideg> steps);
    /// Back to HEARTBEATs; the robot holds its last reference.
    void stopStreaming();
    bool isStreaming() const { return streaming_; }
    /// The references of the SET_REFS sent with this sequence number (the last 4096 kept).
    std::optional<JointCentideg> sentReferences(uint16_t seq) const;
    /// Whether HEARTBEATs go out when nothing else does (off: lets the watchdog trip).
    void setKeepAlive(bool on) { keepAlive_ = on; }

    // --- commands: each returns the sequence number that commandFinished() names -----------
    uint16_t stop();
    uint16_t estop();
    uint16_t clearEstop();
    uint16_t play(uint8_t slot, uint16_t cycles = 0);
    uint16_t setSetup(SimSetup setup); // robots with caps::kSimSetup
    /// STATUS_REQUEST; statusReceived() follows.
    void requestStatus();

    // --- upload ----------------------------------------------------------------------------
    /// Uploads a gait file's bytes into `slot`; uploadFinished() reports the outcome.
    void uploadGait(uint8_t slot, const QByteArray& bytes);
    void abortUpload();
    bool isUploading() const { return upload_.active(); }

    /// Sends any message as it is (tools, tests). Returns its sequence number.
    uint16_t sendMessage(const Message& message);

    LinkStatistics statistics() const;
    void resetStatistics();

Q_SIGNALS:
    void connected(const gs::link::HelloReply& reply);
    /// The link ended; `reason` is empty when disconnectFromRobot() ended it.
    void disconnected(const QString& reason);
    /// Something went wrong, for people (link failures, robot ERRORs, refused commands).
    void errorOccurred(const QString& message);
    void robotError(gs::link::ErrorCode code, const QString& text);
    void feedbackReceived(const gs::link::Feedback& feedback);
    void mocapReceived(const gs::link::Mocap& mocap);
    void statusReceived(const gs::link::Status& status);
    void refClamped(const gs::link::RefClamped& report);
    void commandFinished(quint16 seq, gs::link::MessageType type, bool ok, const QString& message);
    /// A SET_REFS went out; `step` is its index in the schedule, -1 outside one.
    void referencesSent(quint16 seq, const gs::link::JointCentideg& refs, int step);
    void scheduleFinished();
    void uploadProgress(int chunksDone, int chunkCount);
    void uploadFinished(bool ok, const QString& message);
    /// Every frame from the robot, before it is handled.
    void frameReceived(const gs::link::DecodedFrame& frame);

private:
    void onOpened();
    void onBytes(const QByteArray& bytes);
    void drainFrames();
    void onTransportClosed();
    void onTick();
    void onHousekeeping();
    void scheduleTick();
    void handleFrame(const DecodedFrame& frame);
    void handleHandshake(const DecodedFrame& frame);
    void handleUploadStep(const UploadMachine::Step& step);
    void finishCommand(const CommandTracker::Outcome& outcome);
    uint16_t command(const Message& message);
    void sendStreamFrame();
    void endLink(const QString& reason);
    int64_t now_ms() const { return clock_.elapsed(); }
    double now_exact_ms() const { return clock_.nsecsElapsed() / 1e6; }

    std::unique_ptr<Transport> transport_;
    Options options_;
    State state_ = State::Disconnected;
    HelloReply reply_;
    ResyncingDecoder decoder_;
    uint16_t seq_ = 0;
    QElapsedTimer clock_;
    QTimer tick_;
    QTimer housekeeping_;
    QTimer helloTimer_;
    int64_t lastRx_ms_ = 0;
    bool closing_ = false;
    QString lastTransportError_;

    // Streaming
    bool streaming_ = false;
    bool keepAlive_ = true;
    JointCentideg refs_{};
    std::vector<JointCentideg> schedule_;
    size_t scheduleNext_ = 0;
    bool scheduleActive_ = false;
    double tickBase_ms_ = 0;
    int64_t tickIndex_ = 0;
    double lastStreamSend_ms_ = -1;
    struct SentRefs {
        uint16_t seq = 0;
        bool valid = false;
        bool seenInFeedback = false;
        double sentAt_ms = 0;
        JointCentideg refs{};
    };
    std::vector<SentRefs> sentRefs_; // ring indexed by seq % size

    // Commands, upload, status pings
    CommandTracker commands_;
    UploadMachine upload_;
    QTimer uploadTimer_;
    double statusRequestedAt_ms_ = -1;

    // Statistics
    LinkStatistics stats_;
    SequenceGapCounter robotSeq_;
    double firstFeedback_ms_ = -1, lastFeedback_ms_ = -1;
    FrameDecoder::Stats decoderBase_;
    RunningStats refLatency_ms_;

public:
    /// SET_REFS send -> first FEEDBACK that names it: an upper bound of the round trip that
    /// includes waiting for the robot's next FEEDBACK.
    const RunningStats& refLatency() const { return refLatency_ms_; }
};

} // namespace gs::link
