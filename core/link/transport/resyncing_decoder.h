#pragma once
// A FrameDecoder that does not stay stuck behind a false frame header (plain C++). A header
// whose length field was damaged makes the decoder wait for up to 512 payload bytes before it
// can check the CRC and rescan; on a quiet link that can take seconds and swallows the frames
// (resends included) that arrive meanwhile. When bytes stay buffered with no frame completed
// for `stall_ms`, poll() rescans them from the second byte, exactly what the decoder does
// itself once the CRC of the false frame fails. A real frame is never cut by this as long as
// it arrives within stall_ms (the largest frame takes 45 ms at 115200 baud).
#include "link/decoder.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace gs::link {

class ResyncingDecoder {
public:
    explicit ResyncingDecoder(int stall_ms = 200) : stall_ms_(stall_ms) {}

    void feed(const uint8_t* data, size_t size, int64_t now_ms);
    std::optional<DecodedFrame> next() { return decoder_.next(); }
    /// Call regularly, after taking every frame with next(): rescans a stalled buffer. True
    /// when it did (take the frames it found with next()).
    bool poll(int64_t now_ms);
    void reset();

    /// The decoder's counts (bytes rescanned are counted again in bytesFed).
    FrameDecoder::Stats stats() const { return decoder_.stats(); }
    uint64_t resyncs() const { return resyncs_; }
    size_t bufferedBytes() const { return decoder_.bufferedBytes(); }

private:
    void keepTail(const uint8_t* data, size_t size);

    FrameDecoder decoder_;
    std::vector<uint8_t> tail_; // the last bytes fed: the decoder's buffer is a suffix of them
    int stall_ms_;
    int64_t heldSince_ms_ = -1; // bytes buffered and no frame completed since then
    uint64_t framesBefore_ = 0;
    uint64_t resyncs_ = 0;
};

} // namespace gs::link
