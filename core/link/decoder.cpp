#include "link/decoder.h"

#include "link/wire.h"

#include <algorithm>
#include <cstring>

namespace gs::link {

void FrameDecoder::feed(const uint8_t* data, size_t size) {
    while (size > 0) {
        // parse() leaves less than kMaxFrameSize bytes, so each round takes at least
        // kMaxFrameSize + 1 new bytes.
        const size_t n = std::min(size, buffer_.size() - size_);
        std::memcpy(buffer_.data() + size_, data, n);
        size_ += n;
        data += n;
        size -= n;
        stats_.bytesFed += n;
        parse();
    }
}

std::optional<DecodedFrame> FrameDecoder::next() {
    if (pending_.empty())
        return std::nullopt;
    DecodedFrame frame = std::move(pending_.front());
    pending_.pop_front();
    return frame;
}

void FrameDecoder::reset() {
    size_ = 0;
    pending_.clear();
}

void FrameDecoder::parse() {
    const uint8_t* const buf = buffer_.data();
    size_t pos = 0;
    while (pos < size_) {
        if (buf[pos] != kSync0) {
            const void* found = std::memchr(buf + pos, kSync0, size_ - pos);
            const size_t next = found ? static_cast<const uint8_t*>(found) - buf : size_;
            stats_.bytesSkipped += next - pos;
            pos = next;
            continue;
        }
        const size_t avail = size_ - pos;
        if (avail < 2)
            break; // a lone sync byte: wait for the next one
        if (buf[pos + 1] != kSync1) {
            ++stats_.bytesSkipped;
            ++pos;
            continue;
        }
        if (avail < kHeaderSize)
            break;
        const size_t payloadSize = wire::getU16(buf + pos + 2);
        if (payloadSize > kMaxPayloadSize) {
            ++stats_.lengthErrors;
            ++stats_.bytesSkipped;
            ++pos;
            continue;
        }
        const size_t frameSize = kFrameOverhead + payloadSize;
        if (avail < frameSize)
            break;
        const uint16_t crc = wire::getU16(buf + pos + kHeaderSize + payloadSize);
        if (crc != frameCrc(buf + pos, payloadSize)) {
            ++stats_.crcErrors;
            ++stats_.bytesSkipped;
            ++pos;
            continue;
        }
        accept(buf + pos, payloadSize);
        pos += frameSize;
    }
    size_ -= pos;
    std::memmove(buffer_.data(), buf + pos, size_);
}

void FrameDecoder::accept(const uint8_t* frame, size_t payloadSize) {
    DecodedFrame decoded;
    decoded.seq = wire::getU16(frame + 5);
    switch (decodePayload(frame[4], frame + kHeaderSize, payloadSize, decoded.message)) {
    case PayloadStatus::UnknownType:
        ++stats_.unknownTypes;
        return;
    case PayloadStatus::BadLayout:
        ++stats_.payloadErrors;
        return;
    case PayloadStatus::Ok:
        break;
    }
    ++stats_.framesOk;
    if (pending_.size() >= kMaxPendingFrames) {
        pending_.pop_front();
        ++stats_.framesDropped;
    }
    pending_.push_back(std::move(decoded));
}

} // namespace gs::link
