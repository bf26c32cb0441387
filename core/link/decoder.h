#pragma once
// Streaming decoder of link frames (frame layout in link/frame.h). Feed it whatever the
// transport delivers, in pieces of any size, then take the frames with next().
//
// It resynchronises after garbage: on a bad CRC or an impossible length it drops only the
// first sync byte and searches again, so a valid frame hidden behind a false header is still
// found. A frame whose CRC is right but whose type is unknown or whose payload does not
// match the type's layout is dropped whole. Memory is bounded: a fixed input buffer of
// 2 * kMaxFrameSize bytes and at most kMaxPendingFrames decoded frames waiting; beyond that
// the oldest waiting frame is dropped (counted). Call next() until it is empty after each
// feed() and nothing is dropped: one feed() of N bytes yields at most N / kFrameOverhead
// frames.
#include "link/frame.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

namespace gs::link {

class FrameDecoder {
public:
    static constexpr size_t kMaxPendingFrames = 512;

    struct Stats {
        uint64_t bytesFed = 0;
        uint64_t framesOk = 0;      // frames decoded into a Message
        uint64_t crcErrors = 0;     // a header was found, the CRC did not match
        uint64_t lengthErrors = 0;  // length field above kMaxPayloadSize (oversized frame)
        uint64_t payloadErrors = 0; // CRC right, payload size not the type's layout
        uint64_t unknownTypes = 0;  // CRC right, type id not known
        uint64_t bytesSkipped = 0;  // bytes discarded while looking for a frame
        uint64_t framesDropped = 0; // in framesOk, but dropped: kMaxPendingFrames waited
        bool operator==(const Stats&) const = default;
    };

    void feed(const uint8_t* data, size_t size);

    /// The oldest decoded frame not yet taken, if any.
    std::optional<DecodedFrame> next();

    size_t pendingFrames() const { return pending_.size(); }
    /// Bytes held while waiting for the rest of a frame (< kMaxFrameSize after feed()).
    size_t bufferedBytes() const { return size_; }
    Stats stats() const { return stats_; }

    /// Forgets buffered bytes and waiting frames (e.g. after a reconnect); keeps the stats.
    void reset();

private:
    void parse();
    void accept(const uint8_t* frame, size_t payloadSize);

    std::array<uint8_t, 2 * kMaxFrameSize> buffer_{};
    size_t size_ = 0;
    std::deque<DecodedFrame> pending_;
    Stats stats_;
};

} // namespace gs::link
