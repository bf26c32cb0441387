#include "link/protocol.h"

namespace gs::link {

std::string_view messageTypeName(MessageType type) {
    switch (type) {
    case MessageType::Hello:
        return "HELLO";
    case MessageType::HelloReply:
        return "HELLO_REPLY";
    case MessageType::Heartbeat:
        return "HEARTBEAT";
    case MessageType::Ack:
        return "ACK";
    case MessageType::Nack:
        return "NACK";
    case MessageType::Error:
        return "ERROR";
    case MessageType::SetRefs:
        return "SET_REFS";
    case MessageType::Feedback:
        return "FEEDBACK";
    case MessageType::RefClamped:
        return "REF_CLAMPED";
    case MessageType::StatusRequest:
        return "STATUS_REQUEST";
    case MessageType::Status:
        return "STATUS";
    case MessageType::Mocap:
        return "MOCAP";
    case MessageType::UploadBegin:
        return "UPLOAD_BEGIN";
    case MessageType::UploadChunk:
        return "UPLOAD_CHUNK";
    case MessageType::UploadEnd:
        return "UPLOAD_END";
    case MessageType::UploadAbort:
        return "UPLOAD_ABORT";
    case MessageType::UploadAck:
        return "UPLOAD_ACK";
    case MessageType::Play:
        return "PLAY";
    case MessageType::Stop:
        return "STOP";
    case MessageType::EStop:
        return "ESTOP";
    case MessageType::ClearEStop:
        return "CLEAR_ESTOP";
    case MessageType::SetSetup:
        return "SET_SETUP";
    }
    return "UNKNOWN";
}

bool isKnownMessageType(uint8_t type) {
    return messageTypeName(static_cast<MessageType>(type)) != "UNKNOWN";
}

std::string_view errorCodeName(ErrorCode code) {
    switch (code) {
    case ErrorCode::None:
        return "NONE";
    case ErrorCode::Auth:
        return "AUTH";
    case ErrorCode::VersionMismatch:
        return "VERSION_MISMATCH";
    case ErrorCode::JointCountMismatch:
        return "JOINT_COUNT_MISMATCH";
    case ErrorCode::NotConnected:
        return "NOT_CONNECTED";
    case ErrorCode::BadPayload:
        return "BAD_PAYLOAD";
    case ErrorCode::UnknownType:
        return "UNKNOWN_TYPE";
    case ErrorCode::BadState:
        return "BAD_STATE";
    case ErrorCode::EStopActive:
        return "ESTOP_ACTIVE";
    case ErrorCode::BadSlot:
        return "BAD_SLOT";
    case ErrorCode::SlotEmpty:
        return "SLOT_EMPTY";
    case ErrorCode::UploadFailed:
        return "UPLOAD_FAILED";
    case ErrorCode::WatchdogTimeout:
        return "WATCHDOG_TIMEOUT";
    case ErrorCode::Busy:
        return "BUSY";
    case ErrorCode::ServoFault:
        return "SERVO_FAULT";
    case ErrorCode::Internal:
        return "INTERNAL";
    }
    return "UNKNOWN";
}

std::string_view uploadStatusName(UploadStatus status) {
    switch (status) {
    case UploadStatus::Ok:
        return "OK";
    case UploadStatus::NotStarted:
        return "NOT_STARTED";
    case UploadStatus::BadSlot:
        return "BAD_SLOT";
    case UploadStatus::TooLarge:
        return "TOO_LARGE";
    case UploadStatus::BadChunkIndex:
        return "BAD_CHUNK_INDEX";
    case UploadStatus::BadChunkSize:
        return "BAD_CHUNK_SIZE";
    case UploadStatus::Overflow:
        return "OVERFLOW";
    case UploadStatus::Incomplete:
        return "INCOMPLETE";
    case UploadStatus::ChecksumMismatch:
        return "CHECKSUM_MISMATCH";
    case UploadStatus::SizeMismatch:
        return "SIZE_MISMATCH";
    case UploadStatus::InvalidGait:
        return "INVALID_GAIT";
    case UploadStatus::Busy:
        return "BUSY";
    case UploadStatus::StorageError:
        return "STORAGE_ERROR";
    case UploadStatus::Aborted:
        return "ABORTED";
    }
    return "UNKNOWN";
}

} // namespace gs::link
