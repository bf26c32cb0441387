#pragma once
// Constants of the Ragno link protocol, version 1 (docs/robot-protocol.md): frame sizes,
// message type ids, error and upload status codes, flag and capability bits. Values only;
// the message structs are in link/messages.h, framing in link/frame.h.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace gs::link {

constexpr uint16_t kProtocolVersion = 1;
constexpr int kJointCount = 18; // index leg*3 + joint, as in gs::robot

// Frame: sync(2) length(2) type(1) seq(2) payload(length) crc(2), little-endian.
constexpr uint8_t kSync0 = 0xA5;
constexpr uint8_t kSync1 = 0x5A;
constexpr size_t kHeaderSize = 7;
constexpr size_t kCrcSize = 2;
constexpr size_t kFrameOverhead = kHeaderSize + kCrcSize;
constexpr size_t kMaxPayloadSize = 512;
constexpr size_t kMaxFrameSize = kMaxPayloadSize + kFrameOverhead; // 521 bytes

// Field limits (bytes). Strings are UTF-8 with a one-byte length prefix.
constexpr size_t kMaxNameSize = 32;
constexpr size_t kMaxTokenSize = 64;
constexpr size_t kMaxErrorTextSize = 128;
constexpr size_t kMaxChunkDataSize = 256;

/// Message type ids (frame byte 4). 0x00 and 0xFF are reserved and never valid.
enum class MessageType : uint8_t {
    Hello = 0x01,         // host -> robot
    HelloReply = 0x02,    // robot -> host
    Heartbeat = 0x03,     // both
    Ack = 0x04,           // robot -> host
    Nack = 0x05,          // robot -> host
    Error = 0x06,         // both
    SetRefs = 0x10,       // host -> robot
    Feedback = 0x11,      // robot -> host
    RefClamped = 0x12,    // robot -> host
    StatusRequest = 0x13, // host -> robot
    Status = 0x14,        // robot -> host
    Mocap = 0x15,         // robot -> host (extension, caps::kMocap)
    UploadBegin = 0x20,   // host -> robot
    UploadChunk = 0x21,   // host -> robot
    UploadEnd = 0x22,     // host -> robot
    UploadAbort = 0x23,   // host -> robot
    UploadAck = 0x24,     // robot -> host
    Play = 0x30,          // host -> robot
    Stop = 0x31,          // host -> robot
    EStop = 0x32,         // host -> robot
    ClearEStop = 0x33,    // host -> robot
    SetSetup = 0x40,      // host -> robot (extension, caps::kSimSetup)
};

/// ERROR and NACK codes. Receivers treat a code they do not know as a generic failure.
enum class ErrorCode : uint8_t {
    None = 0,
    Auth = 1,               // missing or wrong token on a non-loopback listener
    VersionMismatch = 2,    // HELLO's protocol version is not spoken by the robot
    JointCountMismatch = 3, // HELLO's joint count is not the robot's
    NotConnected = 4,       // a command before a successful HELLO
    BadPayload = 5,         // the payload does not match the type's layout
    UnknownType = 6,        // a message type the receiver does not know
    BadState = 7,           // the command is not allowed in the current state
    EStopActive = 8,        // motion refused until CLEAR_ESTOP
    BadSlot = 9,            // gait slot out of range
    SlotEmpty = 10,         // PLAY of a slot without a valid gait
    UploadFailed = 11,      // see the UPLOAD_ACK status
    WatchdogTimeout = 12,   // no frame from the host for 300 ms: robot went to neutral
    Busy = 13,              // the robot cannot take the command now (e.g. slot playing)
    ServoFault = 14,        // a servo reported a fault
    Internal = 15,          // anything else on the robot
};

/// UPLOAD_ACK status.
enum class UploadStatus : uint8_t {
    Ok = 0,
    NotStarted = 1,       // CHUNK or END without a BEGIN
    BadSlot = 2,          // slot out of range
    TooLarge = 3,         // total size above the robot's maximum, or zero
    BadChunkIndex = 4,    // not the next chunk (nor a repeat of the last one)
    BadChunkSize = 5,     // empty chunk, or larger than the negotiated chunk size
    Overflow = 6,         // more data than BEGIN announced
    Incomplete = 7,       // END before every chunk arrived
    ChecksumMismatch = 8, // CRC-32 of the received data differs from BEGIN's
    SizeMismatch = 9,     // END's size or checksum differs from BEGIN's
    InvalidGait = 10,     // checksum right, but the robot cannot parse the gait
    Busy = 11,            // the slot is playing
    StorageError = 12,    // writing the robot's storage failed
    Aborted = 13,         // answer to UPLOAD_ABORT
};

/// UPLOAD_ACK chunk indices that are not data chunks.
constexpr uint16_t kAckIndexBegin = 0xFFFF;
constexpr uint16_t kAckIndexEnd = 0xFFFE;
constexpr uint16_t kAckIndexAbort = 0xFFFD;
constexpr uint16_t kMaxChunkCount = 0xFFF0;

/// STATUS robot state.
enum class RobotState : uint8_t {
    Idle = 0,      // holding the last pose, nothing streaming
    Streaming = 1, // following SET_REFS
    Playing = 2,   // playing an uploaded gait
    Watchdog = 3,  // watchdog tripped: moved to the neutral pose
    EStopped = 4,  // frozen until CLEAR_ESTOP
    Fault = 5,     // servo or sensor fault
};

/// FEEDBACK and STATUS flag bits.
namespace flags {
constexpr uint16_t kEStop = 1u << 0;
constexpr uint16_t kWatchdog = 1u << 1;
constexpr uint16_t kPlaying = 1u << 2;
constexpr uint16_t kStreaming = 1u << 3;
constexpr uint16_t kRefClamped = 1u << 4; // a reference was clamped since the last FEEDBACK
constexpr uint16_t kUploading = 1u << 5;
constexpr uint16_t kLowBattery = 1u << 6;
constexpr uint16_t kServoFault = 1u << 7;
constexpr uint16_t kImuFault = 1u << 8;
} // namespace flags

/// HELLO / HELLO_REPLY capability bits.
namespace caps {
constexpr uint32_t kFeedback = 1u << 0;      // sends FEEDBACK
constexpr uint32_t kImu = 1u << 1;           // FEEDBACK carries accelerometer and gyroscope
constexpr uint32_t kUpload = 1u << 2;        // UPLOAD_* and gait slots
constexpr uint32_t kPlay = 1u << 3;          // PLAY of uploaded gaits
constexpr uint32_t kClampReport = 1u << 4;   // sends REF_CLAMPED
constexpr uint32_t kTokenRequired = 1u << 5; // the listener requires a HELLO token
// Extensions (docs/robot-protocol.md, "Extensions"): a host sets the bit in HELLO to ask for
// the feature, the robot sets it in HELLO_REPLY if it offers it.
constexpr uint32_t kMocap = 1u << 6;    // MOCAP after every FEEDBACK (simulated motion capture)
constexpr uint32_t kSimSetup = 1u << 7; // SET_SETUP: the robot is a simulator, setup selectable
} // namespace caps

/// SET_SETUP setups (the measurement format's `setup`).
enum class SimSetup : uint8_t {
    Floor = 0, // free on a flat floor
    Stand = 1, // trunk clamped on a stand, feet in the air
};

/// "HELLO", "SET_REFS", ... ; "UNKNOWN" for ids not in MessageType.
std::string_view messageTypeName(MessageType type);
std::string_view errorCodeName(ErrorCode code);
std::string_view uploadStatusName(UploadStatus status);
bool isKnownMessageType(uint8_t type);

} // namespace gs::link
