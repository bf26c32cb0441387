#include "link/transport/resyncing_decoder.h"

#include <algorithm>

namespace gs::link {

namespace {
constexpr size_t kTailSize = 2 * kMaxFrameSize;
}

void ResyncingDecoder::keepTail(const uint8_t* data, size_t size) {
    if (size >= kTailSize) {
        tail_.assign(data + size - kTailSize, data + size);
        return;
    }
    tail_.insert(tail_.end(), data, data + size);
    if (tail_.size() > kTailSize)
        tail_.erase(tail_.begin(), tail_.begin() + static_cast<long>(tail_.size() - kTailSize));
}

void ResyncingDecoder::feed(const uint8_t* data, size_t size, int64_t now_ms) {
    keepTail(data, size);
    decoder_.feed(data, size);
    const uint64_t frames = decoder_.stats().framesOk;
    if (frames != framesBefore_ || decoder_.bufferedBytes() == 0)
        heldSince_ms_ = decoder_.bufferedBytes() > 0 ? now_ms : -1;
    else if (heldSince_ms_ < 0)
        heldSince_ms_ = now_ms;
    framesBefore_ = frames;
}

bool ResyncingDecoder::poll(int64_t now_ms) {
    if (heldSince_ms_ < 0 || now_ms - heldSince_ms_ < stall_ms_)
        return false;
    const size_t held = std::min(decoder_.bufferedBytes(), tail_.size());
    if (held == 0) {
        heldSince_ms_ = -1;
        return false;
    }
    const std::vector<uint8_t> rescan(tail_.end() - static_cast<long>(held) + 1, tail_.end());
    ++resyncs_;
    decoder_.reset();
    tail_.clear();
    heldSince_ms_ = -1;
    framesBefore_ = decoder_.stats().framesOk;
    feed(rescan.data(), rescan.size(), now_ms);
    return true;
}

void ResyncingDecoder::reset() {
    decoder_.reset();
    tail_.clear();
    heldSince_ms_ = -1;
    framesBefore_ = decoder_.stats().framesOk;
}

} // namespace gs::link
