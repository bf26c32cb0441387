#include "link/frame.h"

#include "link/crc16.h"
#include "link/wire.h"

#include <stdexcept>
#include <string>

namespace gs::link {
namespace {

// Writes the header with a zero length, the payload via `writePayload`, then patches the
// length and appends the CRC.
template <class F>
void appendFrameWith(std::vector<uint8_t>& out, uint8_t type, uint16_t seq, F&& writePayload) {
    const size_t start = out.size();
    out.insert(out.end(), {kSync0, kSync1, 0, 0, type, 0, 0});
    wire::putU16(out.data() + start + 5, seq);
    try {
        writePayload();
    } catch (...) {
        out.resize(start);
        throw;
    }
    const size_t payloadSize = out.size() - start - kHeaderSize;
    if (payloadSize > kMaxPayloadSize) {
        out.resize(start);
        throw std::invalid_argument("link: payload of " + std::to_string(payloadSize) +
                                    " bytes, at most " + std::to_string(kMaxPayloadSize) +
                                    " allowed");
    }
    wire::putU16(out.data() + start + 2, static_cast<uint16_t>(payloadSize));
    const uint16_t crc = frameCrc(out.data() + start, payloadSize);
    out.push_back(static_cast<uint8_t>(crc));
    out.push_back(static_cast<uint8_t>(crc >> 8));
}

} // namespace

uint16_t frameCrc(const uint8_t* frame, size_t payloadSize) {
    return crc16CcittFalse(frame + 2, kHeaderSize - 2 + payloadSize);
}

void appendFrame(std::vector<uint8_t>& out, const Message& message, uint16_t seq) {
    appendFrameWith(out, static_cast<uint8_t>(messageType(message)), seq,
                    [&] { encodePayload(message, out); });
}

std::vector<uint8_t> encode(const Message& message, uint16_t seq) {
    std::vector<uint8_t> out;
    out.reserve(kMaxFrameSize);
    appendFrame(out, message, seq);
    return out;
}

std::vector<uint8_t> encodeRawFrame(uint8_t type, uint16_t seq, const uint8_t* payload,
                                    size_t size) {
    std::vector<uint8_t> out;
    out.reserve(kFrameOverhead + size);
    appendFrameWith(out, type, seq, [&] { out.insert(out.end(), payload, payload + size); });
    return out;
}

} // namespace gs::link
