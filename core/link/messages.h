#pragma once
// The messages of the Ragno link protocol, version 1 (docs/robot-protocol.md), one struct
// per type, and their payload codec. Angles are int16 centidegrees (cdeg) relative to the
// neutral pose, joint index leg*3 + joint. Every variable-size field is bounded (protocol.h),
// so a decoded message never holds more than kMaxPayloadSize bytes.
#include "link/protocol.h"

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace gs::link {

using JointCentideg = std::array<int16_t, kJointCount>;

/// host -> robot, first frame of a connection.
struct Hello {
    static constexpr MessageType kType = MessageType::Hello;
    uint16_t protocolVersion = kProtocolVersion;
    uint8_t jointCount = kJointCount;
    uint32_t capabilities = 0;    // caps:: bits the host understands
    uint8_t feedbackRate_hz = 10; // requested FEEDBACK rate, 0 = none
    std::string name;             // the host's name, <= kMaxNameSize bytes
    std::string token;            // empty = none, <= kMaxTokenSize bytes
    bool operator==(const Hello&) const = default;
};

/// robot -> host, answer to an accepted HELLO.
struct HelloReply {
    static constexpr MessageType kType = MessageType::HelloReply;
    uint16_t protocolVersion = kProtocolVersion; // the version the connection speaks
    uint8_t jointCount = kJointCount;
    uint32_t capabilities = 0;
    uint8_t feedbackRate_hz = 10;              // negotiated: min(requested, robot maximum)
    uint8_t gaitSlots = 0;                     // slots 0 .. gaitSlots-1 (at most 16)
    uint16_t maxChunkSize = kMaxChunkDataSize; // largest UPLOAD_CHUNK data the robot takes
    uint32_t maxGaitSize = 0;                  // bytes
    std::string name;                          // the robot's name, <= kMaxNameSize bytes
    bool operator==(const HelloReply&) const = default;
};

/// both ways; keeps the watchdog fed when nothing else is sent.
struct Heartbeat {
    static constexpr MessageType kType = MessageType::Heartbeat;
    uint32_t time_ms = 0; // sender's clock
    bool operator==(const Heartbeat&) const = default;
};

/// robot -> host: the command with this sequence number was accepted.
struct Ack {
    static constexpr MessageType kType = MessageType::Ack;
    uint16_t ackedSeq = 0;
    MessageType ackedType{};
    bool operator==(const Ack&) const = default;
};

/// robot -> host: the command with this sequence number was refused.
struct Nack {
    static constexpr MessageType kType = MessageType::Nack;
    uint16_t ackedSeq = 0;
    MessageType ackedType{};
    ErrorCode code = ErrorCode::None;
    bool operator==(const Nack&) const = default;
};

/// both ways: a connection-level error (AUTH, VERSION_MISMATCH, WATCHDOG_TIMEOUT, ...).
struct Error {
    static constexpr MessageType kType = MessageType::Error;
    ErrorCode code = ErrorCode::None;
    std::string text; // <= kMaxErrorTextSize bytes
    bool operator==(const Error&) const = default;
};

/// host -> robot, at 10 Hz while streaming.
struct SetRefs {
    static constexpr MessageType kType = MessageType::SetRefs;
    JointCentideg refs_cdeg{};
    bool operator==(const SetRefs&) const = default;
};

/// robot -> host, at the negotiated rate.
struct Feedback {
    static constexpr MessageType kType = MessageType::Feedback;
    uint32_t robotTime_ms = 0;
    uint16_t refSeq = 0; // sequence number of the last SET_REFS applied
    JointCentideg angles_cdeg{};
    std::array<int16_t, 2> acc_cm_s2{};   // specific force x, y in the trunk frame
    std::array<int16_t, 3> gyro_ddeg_s{}; // angular rate x, y, z in 0.1 deg/s
    uint16_t flags = 0;                   // flags:: bits
    bool operator==(const Feedback&) const = default;
};

/// robot -> host: some references of a SET_REFS were outside the joint ranges.
struct RefClamped {
    static constexpr MessageType kType = MessageType::RefClamped;
    uint16_t refSeq = 0;
    uint32_t clampedMask = 0; // bit i: joint i was clamped (bits 18..31 zero)
    JointCentideg applied_cdeg{};
    bool operator==(const RefClamped&) const = default;
};

struct StatusRequest {
    static constexpr MessageType kType = MessageType::StatusRequest;
    bool operator==(const StatusRequest&) const = default;
};

/// robot -> host: on request, on every state change, and at 1 Hz.
struct Status {
    static constexpr MessageType kType = MessageType::Status;
    uint32_t robotTime_ms = 0;
    RobotState state = RobotState::Idle;
    uint16_t flags = 0;
    uint16_t battery_mv = 0;
    uint16_t validSlots = 0;    // bit s: slot s holds a valid gait
    uint8_t playingSlot = 0xFF; // 0xFF = none
    uint16_t cyclesDone = 0;
    bool operator==(const Status&) const = default;
};

/// robot -> host, after every FEEDBACK when both sides set caps::kMocap: what a motion-capture
/// system would measure. Positions in micrometres, angles in millidegrees.
struct Mocap {
    static constexpr MessageType kType = MessageType::Mocap;
    uint32_t robotTime_ms = 0;         // that of the FEEDBACK it belongs to
    std::array<int32_t, 18> feet_um{}; // foot tips in the trunk frame, leg-major x, y, z
    std::array<int32_t, 3> trunk_um{}; // trunk centre in the world frame
    std::array<int32_t, 3> rpy_mdeg{}; // trunk roll, pitch, yaw: R = Rz(yaw) Rx(pitch) Ry(roll)
    bool operator==(const Mocap&) const = default;
};

struct UploadBegin {
    static constexpr MessageType kType = MessageType::UploadBegin;
    uint8_t slot = 0;
    uint32_t totalSize = 0;  // bytes of the whole gait
    uint16_t chunkCount = 0; // <= kMaxChunkCount
    uint32_t gaitCrc32 = 0;  // CRC-32 (link/crc32.h) of the whole gait
    bool operator==(const UploadBegin&) const = default;
};

struct UploadChunk {
    static constexpr MessageType kType = MessageType::UploadChunk;
    uint16_t index = 0;
    std::vector<uint8_t> data; // <= kMaxChunkDataSize bytes
    bool operator==(const UploadChunk&) const = default;
};

/// The commit: the robot verifies size and checksum before marking the slot valid.
struct UploadEnd {
    static constexpr MessageType kType = MessageType::UploadEnd;
    uint8_t slot = 0;
    uint32_t totalSize = 0;
    uint32_t gaitCrc32 = 0;
    bool operator==(const UploadEnd&) const = default;
};

struct UploadAbort {
    static constexpr MessageType kType = MessageType::UploadAbort;
    uint8_t slot = 0;
    bool operator==(const UploadAbort&) const = default;
};

/// robot -> host, answer to every UPLOAD_* frame.
struct UploadAck {
    static constexpr MessageType kType = MessageType::UploadAck;
    uint8_t slot = 0;
    uint16_t chunkIndex = 0; // chunk index, or kAckIndexBegin / kAckIndexEnd / kAckIndexAbort
    UploadStatus status = UploadStatus::Ok;
    uint32_t bytesReceived = 0; // data bytes the robot holds for this upload
    bool operator==(const UploadAck&) const = default;
};

struct Play {
    static constexpr MessageType kType = MessageType::Play;
    uint8_t slot = 0;
    uint16_t cycles = 0; // 0 = until STOP
    bool operator==(const Play&) const = default;
};

/// Ends streaming or playing; the robot walks back to the neutral pose.
struct Stop {
    static constexpr MessageType kType = MessageType::Stop;
    bool operator==(const Stop&) const = default;
};

/// Freezes every joint where it is, at once; motion refused until CLEAR_ESTOP.
struct EStop {
    static constexpr MessageType kType = MessageType::EStop;
    bool operator==(const EStop&) const = default;
};

struct ClearEStop {
    static constexpr MessageType kType = MessageType::ClearEStop;
    bool operator==(const ClearEStop&) const = default;
};

/// host -> robot, only to a robot with caps::kSimSetup: rebuilds the simulated robot at rest
/// in the neutral pose in this setup (ACK when done).
struct SetSetup {
    static constexpr MessageType kType = MessageType::SetSetup;
    SimSetup setup = SimSetup::Floor;
    bool operator==(const SetSetup&) const = default;
};

using Message =
    std::variant<Hello, HelloReply, Heartbeat, Ack, Nack, Error, SetRefs, Feedback, RefClamped,
                 StatusRequest, Status, UploadBegin, UploadChunk, UploadEnd, UploadAbort, UploadAck,
                 Play, Stop, EStop, ClearEStop, Mocap, SetSetup>;

MessageType messageType(const Message& message);

/// Appends the payload of `message` to `out`. Throws std::invalid_argument naming the field
/// and its size if a string or the chunk data exceeds its limit.
void encodePayload(const Message& message, std::vector<uint8_t>& out);

enum class PayloadStatus { Ok, UnknownType, BadLayout };

/// Decodes a payload of the given type id. BadLayout: the size does not match the type's
/// layout (truncated, trailing bytes, a length prefix beyond the payload or a field limit).
PayloadStatus decodePayload(uint8_t type, const uint8_t* payload, size_t size, Message& out);

/// Degrees -> centidegrees, rounded and saturated to int16. Throws std::invalid_argument
/// for NaN.
int16_t centidegFromDeg(double deg);
inline double degFromCentideg(int16_t cdeg) {
    return cdeg / 100.0;
}

} // namespace gs::link
