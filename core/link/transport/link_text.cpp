#include "link/transport/link_text.h"

#include <array>
#include <utility>

namespace gs::link {

std::string errorCodeText(ErrorCode code) {
    const char* why = "";
    switch (code) {
    case ErrorCode::None:
        why = "no error";
        break;
    case ErrorCode::Auth:
        why = "missing or wrong token";
        break;
    case ErrorCode::VersionMismatch:
        why = "the robot speaks another protocol version";
        break;
    case ErrorCode::JointCountMismatch:
        why = "the robot has another number of joints";
        break;
    case ErrorCode::NotConnected:
        why = "a command before a successful HELLO";
        break;
    case ErrorCode::BadPayload:
        why = "the robot could not decode a frame";
        break;
    case ErrorCode::UnknownType:
        why = "the robot does not know the message type";
        break;
    case ErrorCode::BadState:
        why = "not allowed in the robot's current state";
        break;
    case ErrorCode::EStopActive:
        why = "e-stopped: motion refused until CLEAR_ESTOP";
        break;
    case ErrorCode::BadSlot:
        why = "gait slot out of range";
        break;
    case ErrorCode::SlotEmpty:
        why = "the slot holds no valid gait";
        break;
    case ErrorCode::UploadFailed:
        why = "upload failed";
        break;
    case ErrorCode::WatchdogTimeout:
        why = "nothing from the host for 300 ms: the robot went to neutral";
        break;
    case ErrorCode::Busy:
        why = "the robot is busy";
        break;
    case ErrorCode::ServoFault:
        why = "a servo reported a fault";
        break;
    case ErrorCode::Internal:
        why = "internal robot error";
        break;
    }
    const std::string_view name = errorCodeName(code);
    if (name == "UNKNOWN")
        return "error code " + std::to_string(static_cast<int>(code)) + " (unknown)";
    return std::string(name) + " (" + why + ")";
}

std::string uploadStatusText(UploadStatus status) {
    const char* why = "";
    switch (status) {
    case UploadStatus::Ok:
        why = "accepted";
        break;
    case UploadStatus::NotStarted:
        why = "no upload in progress";
        break;
    case UploadStatus::BadSlot:
        why = "slot out of range";
        break;
    case UploadStatus::TooLarge:
        why = "the gait is too large";
        break;
    case UploadStatus::BadChunkIndex:
        why = "not the chunk the robot expected";
        break;
    case UploadStatus::BadChunkSize:
        why = "chunk empty or too large";
        break;
    case UploadStatus::Overflow:
        why = "more data than announced";
        break;
    case UploadStatus::Incomplete:
        why = "not every chunk arrived";
        break;
    case UploadStatus::ChecksumMismatch:
        why = "the CRC-32 of the received data differs from the announced one";
        break;
    case UploadStatus::SizeMismatch:
        why = "UPLOAD_END's size or checksum differs from UPLOAD_BEGIN's";
        break;
    case UploadStatus::InvalidGait:
        why = "the robot cannot parse the gait";
        break;
    case UploadStatus::Busy:
        why = "the slot is playing";
        break;
    case UploadStatus::StorageError:
        why = "writing the robot's storage failed";
        break;
    case UploadStatus::Aborted:
        why = "aborted";
        break;
    }
    const std::string_view name = uploadStatusName(status);
    if (name == "UNKNOWN")
        return "upload status " + std::to_string(static_cast<int>(status)) + " (unknown)";
    return std::string(name) + " (" + why + ")";
}

std::string robotStateText(RobotState state) {
    switch (state) {
    case RobotState::Idle:
        return "idle";
    case RobotState::Streaming:
        return "streaming";
    case RobotState::Playing:
        return "playing";
    case RobotState::Watchdog:
        return "watchdog (at neutral)";
    case RobotState::EStopped:
        return "e-stopped";
    case RobotState::Fault:
        return "fault";
    }
    return "state " + std::to_string(static_cast<int>(state));
}

namespace {
template <size_t N>
std::string bitsText(uint32_t bits, const std::array<std::pair<uint32_t, const char*>, N>& names) {
    std::string out;
    for (const auto& [bit, name] : names)
        if (bits & bit)
            out += (out.empty() ? "" : "|") + std::string(name);
    return out;
}
} // namespace

std::string statusFlagsText(uint16_t f) {
    static constexpr std::array<std::pair<uint32_t, const char*>, 9> names{{
        {flags::kEStop, "ESTOP"},
        {flags::kWatchdog, "WATCHDOG"},
        {flags::kPlaying, "PLAYING"},
        {flags::kStreaming, "STREAMING"},
        {flags::kRefClamped, "REF_CLAMPED"},
        {flags::kUploading, "UPLOADING"},
        {flags::kLowBattery, "LOW_BATTERY"},
        {flags::kServoFault, "SERVO_FAULT"},
        {flags::kImuFault, "IMU_FAULT"},
    }};
    return bitsText(f, names);
}

std::string capabilitiesText(uint32_t c) {
    static constexpr std::array<std::pair<uint32_t, const char*>, 8> names{{
        {caps::kFeedback, "FEEDBACK"},
        {caps::kImu, "IMU"},
        {caps::kUpload, "UPLOAD"},
        {caps::kPlay, "PLAY"},
        {caps::kClampReport, "REF_CLAMPED"},
        {caps::kTokenRequired, "TOKEN_REQUIRED"},
        {caps::kMocap, "MOCAP"},
        {caps::kSimSetup, "SET_SETUP"},
    }};
    return bitsText(c, names);
}

} // namespace gs::link
