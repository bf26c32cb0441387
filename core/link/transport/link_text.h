#pragma once
// Protocol codes and flags in words, for messages to people (plain C++).
#include "link/protocol.h"

#include <string>

namespace gs::link {

/// "SLOT_EMPTY (PLAY of a slot without a valid gait)".
std::string errorCodeText(ErrorCode code);
/// "CHECKSUM_MISMATCH (the received data's checksum differs from BEGIN's)".
std::string uploadStatusText(UploadStatus status);
/// "streaming", "e-stopped", ...
std::string robotStateText(RobotState state);
/// "ESTOP|PLAYING" (empty string for none).
std::string statusFlagsText(uint16_t flags);
/// "FEEDBACK|IMU|UPLOAD|..." (empty string for none).
std::string capabilitiesText(uint32_t caps);

} // namespace gs::link
