#pragma once
// Shared by the link protocol tests: byte helpers, one sample of every message, and
// random messages for the robustness tests.
#include "common/rng.h"
#include "link/crc16.h"
#include "link/crc32.h"
#include "link/decoder.h"
#include "link/frame.h"
#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs::link_test {

using namespace gs::link;

using Bytes = std::vector<uint8_t>;

inline Bytes bytesOf(const char* text) {
    return Bytes(reinterpret_cast<const uint8_t*>(text),
                 reinterpret_cast<const uint8_t*>(text) + std::strlen(text));
}

inline void append(Bytes& to, const Bytes& from) {
    to.insert(to.end(), from.begin(), from.end());
}

inline std::vector<DecodedFrame> drain(FrameDecoder& decoder) {
    std::vector<DecodedFrame> frames;
    while (auto frame = decoder.next())
        frames.push_back(std::move(*frame));
    return frames;
}

inline std::vector<DecodedFrame> decodeAll(const Bytes& stream, FrameDecoder& decoder) {
    decoder.feed(stream.data(), stream.size());
    return drain(decoder);
}

inline JointCentideg ramp(int16_t start, int16_t step) {
    JointCentideg values{};
    for (int i = 0; i < kJointCount; ++i)
        values[i] = static_cast<int16_t>(start + i * step);
    return values;
}

/// One message of each type, with distinctive field values.
inline std::vector<Message> sampleMessages() {
    Feedback feedback;
    feedback.robotTime_ms = 0x89ABCDEF;
    feedback.refSeq = 0xFFFE;
    feedback.angles_cdeg = ramp(-9000, 997);
    feedback.acc_cm_s2 = {-981, 32767};
    feedback.gyro_ddeg_s = {-32768, 12, 4500};
    feedback.flags = flags::kPlaying | flags::kRefClamped;
    return {
        Hello{1, 18, caps::kFeedback | caps::kImu, 50, "gaitstudio 0.1", "s3cret-token"},
        HelloReply{1, 18, caps::kFeedback | caps::kUpload | caps::kTokenRequired, 20, 8, 256, 65536,
                   "Ragno"},
        Heartbeat{0xDEADBEEF},
        Ack{0x1234, MessageType::Play},
        Nack{0x4321, MessageType::Play, ErrorCode::SlotEmpty},
        Error{ErrorCode::Auth, "wrong token"},
        SetRefs{ramp(-6000, 700)},
        feedback,
        RefClamped{77, (1u << 2) | (1u << 17), ramp(-4000, 450)},
        StatusRequest{},
        Status{123456, RobotState::Playing, flags::kPlaying, 7400, 0x0005, 2, 9},
        UploadBegin{3, 100000, 391, 0xCBF43926},
        UploadChunk{390, Bytes{0x00, 0xA5, 0x5A, 0xFF, 0x10}},
        UploadEnd{3, 100000, 0xCBF43926},
        UploadAbort{3},
        UploadAck{3, kAckIndexEnd, UploadStatus::ChecksumMismatch, 100000},
        Play{3, 0},
        Stop{},
        EStop{},
        ClearEStop{},
        Mocap{0x01020304,
              {-1, 2, -3, 4, 170430, -90340, 45140, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
              {-2147483647 - 1, 2147483647, 300000},
              {-180000, 45000, 179999}},
        SetSetup{SimSetup::Stand},
    };
}

inline uint8_t r8(gs::Rng& rng) {
    return static_cast<uint8_t>(rng.next());
}
inline uint16_t r16(gs::Rng& rng) {
    return static_cast<uint16_t>(rng.next());
}
inline uint32_t r32(gs::Rng& rng) {
    return static_cast<uint32_t>(rng.next());
}
inline int16_t ri16(gs::Rng& rng) {
    return static_cast<int16_t>(rng.next());
}
template <size_t N> std::array<int16_t, N> rarr(gs::Rng& rng) {
    std::array<int16_t, N> values{};
    for (int16_t& v : values)
        v = ri16(rng);
    return values;
}
inline std::string rstr(gs::Rng& rng, size_t maxSize) {
    std::string s(rng.below(maxSize + 1), '\0');
    for (char& c : s)
        c = static_cast<char>(rng.next());
    return s;
}
template <class E> E re(gs::Rng& rng) {
    return static_cast<E>(r8(rng));
}

/// A message of a random type with random fields (any value the layout can carry).
inline Message randomMessage(gs::Rng& rng) {
    switch (rng.below(std::variant_size_v<Message>)) {
    case 0:
        return Hello{r16(rng),
                     r8(rng),
                     r32(rng),
                     r8(rng),
                     rstr(rng, kMaxNameSize),
                     rstr(rng, kMaxTokenSize)};
    case 1:
        return HelloReply{r16(rng), r8(rng),  r32(rng), r8(rng),
                          r8(rng),  r16(rng), r32(rng), rstr(rng, kMaxNameSize)};
    case 2:
        return Heartbeat{r32(rng)};
    case 3:
        return Ack{r16(rng), re<MessageType>(rng)};
    case 4:
        return Nack{r16(rng), re<MessageType>(rng), re<ErrorCode>(rng)};
    case 5:
        return Error{re<ErrorCode>(rng), rstr(rng, kMaxErrorTextSize)};
    case 6:
        return SetRefs{rarr<kJointCount>(rng)};
    case 7:
        return Feedback{r32(rng),     r16(rng),     rarr<kJointCount>(rng),
                        rarr<2>(rng), rarr<3>(rng), r16(rng)};
    case 8:
        return RefClamped{r16(rng), r32(rng), rarr<kJointCount>(rng)};
    case 9:
        return StatusRequest{};
    case 10:
        return Status{r32(rng), re<RobotState>(rng), r16(rng), r16(rng), r16(rng), r8(rng),
                      r16(rng)};
    case 11:
        return UploadBegin{r8(rng), r32(rng), r16(rng), r32(rng)};
    case 12: {
        UploadChunk chunk{r16(rng), Bytes(rng.below(kMaxChunkDataSize + 1))};
        for (uint8_t& b : chunk.data)
            b = r8(rng);
        return chunk;
    }
    case 13:
        return UploadEnd{r8(rng), r32(rng), r32(rng)};
    case 14:
        return UploadAbort{r8(rng)};
    case 15:
        return UploadAck{r8(rng), r16(rng), re<UploadStatus>(rng), r32(rng)};
    case 16:
        return Play{r8(rng), r16(rng)};
    case 17:
        return Stop{};
    case 18:
        return EStop{};
    case 20: {
        Mocap mocap{r32(rng), {}, {}, {}};
        for (int32_t& v : mocap.feet_um)
            v = static_cast<int32_t>(r32(rng));
        mocap.trunk_um = {static_cast<int32_t>(r32(rng)), static_cast<int32_t>(r32(rng)), 0};
        mocap.rpy_mdeg = {static_cast<int32_t>(r32(rng)), 0, static_cast<int32_t>(r32(rng))};
        return mocap;
    }
    case 21:
        return SetSetup{re<SimSetup>(rng)};
    default:
        return ClearEStop{};
    }
}

inline Bytes randomBytes(gs::Rng& rng, size_t size) {
    Bytes bytes(size);
    for (uint8_t& b : bytes)
        b = r8(rng);
    return bytes;
}

const char* typeName(const Message& message) {
    return messageTypeName(messageType(message)).data();
}

} // namespace gs::link_test
