#pragma once
// Framing of the link protocol (docs/robot-protocol.md, "Frame"):
//   offset 0  sync 0xA5 0x5A
//          2  payload length N, uint16 (N <= kMaxPayloadSize)
//          4  message type, uint8
//          5  sequence number, uint16
//          7  payload, N bytes
//        7+N  CRC-16/CCITT-FALSE over bytes 2 .. 6+N, uint16
// All multi-byte fields little-endian.
#include "link/messages.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gs::link {

/// A frame taken off the byte stream.
struct DecodedFrame {
    uint16_t seq = 0;
    Message message;
    bool operator==(const DecodedFrame&) const = default;
};

/// The complete frame of `message` with sequence number `seq`. Throws std::invalid_argument
/// (from encodePayload) if a field exceeds its limit.
std::vector<uint8_t> encode(const Message& message, uint16_t seq);

/// Appends the frame to `out` (no allocation once `out` has the capacity).
void appendFrame(std::vector<uint8_t>& out, const Message& message, uint16_t seq);

/// A frame around an arbitrary payload, for tests and tools that need malformed frames.
/// The CRC is correct; `type` need not be known. Throws std::invalid_argument if
/// size > kMaxPayloadSize.
std::vector<uint8_t> encodeRawFrame(uint8_t type, uint16_t seq, const uint8_t* payload,
                                    size_t size);

/// The CRC of a frame whose header and payload are in frame[0 .. kHeaderSize+payloadSize).
uint16_t frameCrc(const uint8_t* frame, size_t payloadSize);

} // namespace gs::link
