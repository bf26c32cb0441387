// The link protocol codec: CRCs, frame layout, every message's round trip, every kind of
// malformed input, and seeded random robustness (docs/robot-protocol.md).
#include "common/rng.h"
#include "link/crc16.h"
#include "link/crc32.h"
#include "link/decoder.h"
#include "link/decoder_bench.h"
#include "link/frame.h"

#include <QTest>

#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace gs::link;

namespace {

using Bytes = std::vector<uint8_t>;

Bytes bytesOf(const char* text) {
    return Bytes(reinterpret_cast<const uint8_t*>(text),
                 reinterpret_cast<const uint8_t*>(text) + std::strlen(text));
}

void append(Bytes& to, const Bytes& from) {
    to.insert(to.end(), from.begin(), from.end());
}

std::vector<DecodedFrame> drain(FrameDecoder& decoder) {
    std::vector<DecodedFrame> frames;
    while (auto frame = decoder.next())
        frames.push_back(std::move(*frame));
    return frames;
}

std::vector<DecodedFrame> decodeAll(const Bytes& stream, FrameDecoder& decoder) {
    decoder.feed(stream.data(), stream.size());
    return drain(decoder);
}

JointCentideg ramp(int16_t start, int16_t step) {
    JointCentideg values{};
    for (int i = 0; i < kJointCount; ++i)
        values[i] = static_cast<int16_t>(start + i * step);
    return values;
}

/// One message of each type, with distinctive field values.
std::vector<Message> sampleMessages() {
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

uint8_t r8(gs::Rng& rng) {
    return static_cast<uint8_t>(rng.next());
}
uint16_t r16(gs::Rng& rng) {
    return static_cast<uint16_t>(rng.next());
}
uint32_t r32(gs::Rng& rng) {
    return static_cast<uint32_t>(rng.next());
}
int16_t ri16(gs::Rng& rng) {
    return static_cast<int16_t>(rng.next());
}
template <size_t N> std::array<int16_t, N> rarr(gs::Rng& rng) {
    std::array<int16_t, N> values{};
    for (int16_t& v : values)
        v = ri16(rng);
    return values;
}
std::string rstr(gs::Rng& rng, size_t maxSize) {
    std::string s(rng.below(maxSize + 1), '\0');
    for (char& c : s)
        c = static_cast<char>(rng.next());
    return s;
}
template <class E> E re(gs::Rng& rng) {
    return static_cast<E>(r8(rng));
}

/// A message of a random type with random fields (any value the layout can carry).
Message randomMessage(gs::Rng& rng) {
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

Bytes randomBytes(gs::Rng& rng, size_t size) {
    Bytes bytes(size);
    for (uint8_t& b : bytes)
        b = r8(rng);
    return bytes;
}

const char* typeName(const Message& message) {
    return messageTypeName(messageType(message)).data();
}

} // namespace

class TestLinkProtocol : public QObject {
    Q_OBJECT

private slots:
    void crcCheckValues() {
        const Bytes check = bytesOf("123456789");
        QCOMPARE(crc16CcittFalse(check.data(), check.size()), uint16_t(0x29B1));
        QCOMPARE(crc16CcittFalse(nullptr, 0), uint16_t(0xFFFF));
        // Incremental update equals one pass.
        QCOMPARE(crc16Update(crc16CcittFalse(check.data(), 4), check.data() + 4, 5),
                 uint16_t(0x29B1));
        QCOMPARE(crc32(check.data(), check.size()), uint32_t(0xCBF43926));
        QCOMPARE(crc32Update(crc32(check.data(), 3), check.data() + 3, 6), uint32_t(0xCBF43926));
        QCOMPARE(crc32(nullptr, 0), uint32_t(0));
    }

    void frameLayoutMatchesTheDocs() {
        // The two examples of docs/robot-protocol.md, byte for byte.
        QCOMPARE(encode(Stop{}, 0x1234),
                 (Bytes{0xA5, 0x5A, 0x00, 0x00, 0x31, 0x34, 0x12, 0xBB, 0x18}));
        QCOMPARE(encode(Heartbeat{1234}, 1), (Bytes{0xA5, 0x5A, 0x04, 0x00, 0x03, 0x01, 0x00, 0xD2,
                                                    0x04, 0x00, 0x00, 0x14, 0x80}));

        SetRefs refs{ramp(-300, 1)}; // ref[0] = -300 cdeg = 0xFED4
        const Bytes frame = encode(refs, 0xBEEF);
        QCOMPARE(frame.size(), kFrameOverhead + 36);
        QCOMPARE(frame[2], uint8_t(36));
        QCOMPARE(frame[3], uint8_t(0));
        QCOMPARE(frame[4], uint8_t(MessageType::SetRefs));
        QCOMPARE(frame[5], uint8_t(0xEF));
        QCOMPARE(frame[6], uint8_t(0xBE));
        QCOMPARE(frame[7], uint8_t(0xD4));
        QCOMPARE(frame[8], uint8_t(0xFE));
        const uint16_t crc = frameCrc(frame.data(), 36);
        QCOMPARE(frame[frame.size() - 2], uint8_t(crc & 0xFF));
        QCOMPARE(frame[frame.size() - 1], uint8_t(crc >> 8));
    }

    void fixedPayloadSizes() {
        // The sizes in the payload tables of docs/robot-protocol.md.
        const auto payloadSize = [](const Message& m) {
            return encode(m, 0).size() - kFrameOverhead;
        };
        QCOMPARE(payloadSize(SetRefs{}), size_t(36));
        QCOMPARE(payloadSize(Feedback{}), size_t(54));
        QCOMPARE(payloadSize(RefClamped{}), size_t(42));
        QCOMPARE(payloadSize(Status{}), size_t(14));
        QCOMPARE(payloadSize(UploadBegin{}), size_t(11));
        QCOMPARE(payloadSize(UploadEnd{}), size_t(9));
        QCOMPARE(payloadSize(UploadAck{}), size_t(8));
        QCOMPARE(payloadSize(Play{}), size_t(3));
        QCOMPARE(payloadSize(Hello{}), size_t(10));
        QCOMPARE(payloadSize(HelloReply{}), size_t(16));
        QCOMPARE(payloadSize(Stop{}), size_t(0));
    }

    void everyTypeIsKnownAndNamed() {
        std::set<std::string_view> names;
        int known = 0;
        for (int id = 0; id < 256; ++id) {
            if (!isKnownMessageType(static_cast<uint8_t>(id)))
                continue;
            ++known;
            names.insert(messageTypeName(static_cast<MessageType>(id)));
        }
        QCOMPARE(known, int(std::variant_size_v<Message>));
        QCOMPARE(names.size(), size_t(known));
        QVERIFY(!isKnownMessageType(0x00));
        QVERIFY(!isKnownMessageType(0xFF));
        QCOMPARE(errorCodeName(ErrorCode::Auth), std::string_view("AUTH"));
        QCOMPARE(uploadStatusName(UploadStatus::ChecksumMismatch),
                 std::string_view("CHECKSUM_MISMATCH"));
    }

    void roundTripEveryMessage() {
        const std::vector<Message> samples = sampleMessages();
        std::set<size_t> covered;
        for (const Message& message : samples)
            covered.insert(message.index());
        QCOMPARE(covered.size(), std::variant_size_v<Message>);

        for (const uint16_t seq : {uint16_t(0), uint16_t(1), uint16_t(0x8000), uint16_t(0xFFFF)}) {
            for (const Message& message : samples) {
                const Bytes frame = encode(message, seq);
                QVERIFY(frame.size() <= kMaxFrameSize);
                QCOMPARE(frame[4], uint8_t(messageType(message)));
                FrameDecoder decoder;
                const auto frames = decodeAll(frame, decoder);
                QVERIFY2(frames.size() == 1, typeName(message));
                QCOMPARE(frames[0].seq, seq);
                QVERIFY2(frames[0].message == message, typeName(message));
                QCOMPARE(decoder.stats().framesOk, uint64_t(1));
                QCOMPARE(decoder.stats().bytesSkipped, uint64_t(0));
                QCOMPARE(decoder.bufferedBytes(), size_t(0));
            }
        }
    }

    void largestMessagesFitAndLimitsAreEnforced() {
        const std::string name(kMaxNameSize, 'n');
        const std::string token(kMaxTokenSize, 't');
        const std::vector<Message> largest = {
            Hello{1, 18, 0, 10, name, token},
            HelloReply{1, 18, 0, 10, 8, 256, 1, name},
            Error{ErrorCode::Internal, std::string(kMaxErrorTextSize, 'e')},
            UploadChunk{7, Bytes(kMaxChunkDataSize, 0xA5)},
        };
        for (const Message& message : largest) {
            const Bytes frame = encode(message, 9);
            QVERIFY(frame.size() <= kMaxFrameSize);
            FrameDecoder decoder;
            const auto frames = decodeAll(frame, decoder);
            QCOMPARE(frames.size(), size_t(1));
            QVERIFY(frames[0].message == message);
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 encode(Hello{1, 18, 0, 10, name + "x", ""}, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 encode(Hello{1, 18, 0, 10, "", token + "x"}, 0));
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            encode(Error{ErrorCode::Internal, std::string(kMaxErrorTextSize + 1, 'e')}, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 encode(UploadChunk{0, Bytes(kMaxChunkDataSize + 1)}, 0));
        const Bytes big(kMaxPayloadSize + 1);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 encodeRawFrame(0x7E, 0, big.data(), big.size()));
        // A failed append leaves the buffer as it was.
        Bytes out = encode(Stop{}, 1);
        const Error tooLong{ErrorCode::Internal, std::string(kMaxErrorTextSize + 1, 'e')};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, appendFrame(out, tooLong, 2));
        QCOMPARE(out, encode(Stop{}, 1));
    }

    void rejectsBadCrc() {
        Bytes stream = encode(SetRefs{ramp(1, 1)}, 5);
        stream[10] ^= 0x01; // a payload bit
        const Bytes good = encode(Heartbeat{42}, 6);
        append(stream, good);
        FrameDecoder decoder;
        const auto frames = decodeAll(stream, decoder);
        QCOMPARE(frames.size(), size_t(1));
        QCOMPARE(frames[0].seq, uint16_t(6));
        QVERIFY(frames[0].message == Message(Heartbeat{42}));
        QCOMPARE(decoder.stats().crcErrors, uint64_t(1));
        QCOMPARE(decoder.stats().framesOk, uint64_t(1));
        QCOMPARE(decoder.stats().bytesSkipped, uint64_t(stream.size() - good.size()));

        // A corrupted CRC field itself.
        Bytes badTail = encode(Stop{}, 1);
        badTail.back() ^= 0x80;
        FrameDecoder second;
        QVERIFY(decodeAll(badTail, second).empty());
        QCOMPARE(second.stats().crcErrors, uint64_t(1));
    }

    void rejectsBadLength() {
        // Length field corrupted in transit: the CRC no longer matches; the next frame is
        // still found.
        Bytes stream = encode(Play{1, 2}, 1);
        stream[2] = 2; // 3 -> 2
        append(stream, encode(Stop{}, 2));
        FrameDecoder decoder;
        auto frames = decodeAll(stream, decoder);
        QCOMPARE(frames.size(), size_t(1));
        QVERIFY(frames[0].message == Message(Stop{}));
        QCOMPARE(decoder.stats().crcErrors, uint64_t(1));

        // A well-formed frame whose length does not fit the type (too long).
        Bytes payload = encode(SetRefs{}, 0);
        payload = Bytes(payload.begin() + 7, payload.end() - 2);
        payload.push_back(0);
        payload.push_back(0);
        FrameDecoder second;
        frames = decodeAll(
            encodeRawFrame(uint8_t(MessageType::SetRefs), 3, payload.data(), payload.size()),
            second);
        QVERIFY(frames.empty());
        QCOMPARE(second.stats().payloadErrors, uint64_t(1));
        QCOMPARE(second.stats().bytesSkipped, uint64_t(0));

        // A payload on a type that has none.
        const uint8_t one = 1;
        FrameDecoder third;
        QVERIFY(decodeAll(encodeRawFrame(uint8_t(MessageType::EStop), 4, &one, 1), third).empty());
        QCOMPARE(third.stats().payloadErrors, uint64_t(1));
    }

    void rejectsUnknownType() {
        Bytes stream;
        const uint8_t payload[3] = {1, 2, 3};
        for (const uint8_t type : {uint8_t(0x00), uint8_t(0x7E), uint8_t(0xFF)})
            append(stream, encodeRawFrame(type, 1, payload, sizeof payload));
        append(stream, encode(EStop{}, 2));
        FrameDecoder decoder;
        const auto frames = decodeAll(stream, decoder);
        QCOMPARE(frames.size(), size_t(1));
        QVERIFY(frames[0].message == Message(EStop{}));
        QCOMPARE(decoder.stats().unknownTypes, uint64_t(3));
        QCOMPARE(decoder.stats().bytesSkipped, uint64_t(0)); // the frames were well formed
    }

    void rejectsTruncatedPayloads() {
        const auto payloadErrorsFor = [](MessageType type, const Bytes& payload) {
            FrameDecoder decoder;
            decoder.feed(encodeRawFrame(uint8_t(type), 0, payload.data(), payload.size()).data(),
                         kFrameOverhead + payload.size());
            return decoder.next() ? uint64_t(99) : decoder.stats().payloadErrors;
        };
        QCOMPARE(payloadErrorsFor(MessageType::SetRefs, Bytes(34)), uint64_t(1));
        QCOMPARE(payloadErrorsFor(MessageType::SetRefs, Bytes(35)), uint64_t(1));
        QCOMPARE(payloadErrorsFor(MessageType::Feedback, Bytes()), uint64_t(1));
        QCOMPARE(payloadErrorsFor(MessageType::Play, Bytes(2)), uint64_t(1));
        // HELLO: fixed part, then a name length pointing past the payload.
        Bytes hello = {1, 0, 18, 0, 0, 0, 0, 10, 5, 'a', 'b'};
        QCOMPARE(payloadErrorsFor(MessageType::Hello, hello), uint64_t(1));
        // A name longer than kMaxNameSize, even though the bytes are there.
        hello = {1, 0, 18, 0, 0, 0, 0, 10, uint8_t(kMaxNameSize + 1)};
        hello.resize(hello.size() + kMaxNameSize + 1, 'x');
        hello.push_back(0); // empty token
        QCOMPARE(payloadErrorsFor(MessageType::Hello, hello), uint64_t(1));
        // The token length missing.
        hello = {1, 0, 18, 0, 0, 0, 0, 10, 0};
        QCOMPARE(payloadErrorsFor(MessageType::Hello, hello), uint64_t(1));
        hello.push_back(0);
        QCOMPARE(payloadErrorsFor(MessageType::Hello, hello), uint64_t(99)); // now complete
        // A chunk whose data length disagrees with the payload.
        QCOMPARE(payloadErrorsFor(MessageType::UploadChunk, Bytes{0, 0, 4, 0, 1, 2, 3}),
                 uint64_t(1));
        QCOMPARE(payloadErrorsFor(MessageType::UploadChunk, Bytes{0, 0, 2, 0, 1, 2, 3}),
                 uint64_t(1));
    }

    void truncatedOnTheWire() {
        // The link drops the end of a frame; the next frame must still come through.
        Bytes stream = encode(Feedback{}, 1);
        stream.resize(20);
        append(stream, encode(Feedback{}, 2));
        FrameDecoder decoder;
        const auto frames = decodeAll(stream, decoder);
        QCOMPARE(frames.size(), size_t(1));
        QCOMPARE(frames[0].seq, uint16_t(2));
        QCOMPARE(decoder.stats().crcErrors, uint64_t(1));
        QCOMPARE(decoder.stats().bytesSkipped, uint64_t(20));
        QCOMPARE(decoder.bufferedBytes(), size_t(0));
    }

    void rejectsOversizedFrames() {
        // A header announcing more than kMaxPayloadSize is rejected at once: the decoder does
        // not wait for (or buffer) the announced bytes.
        for (const uint16_t length : {uint16_t(kMaxPayloadSize + 1), uint16_t(0xFFFF)}) {
            Bytes stream = {kSync0, kSync1, uint8_t(length), uint8_t(length >> 8), 0x10, 0, 0};
            append(stream, encode(Stop{}, 3));
            FrameDecoder decoder;
            const auto frames = decodeAll(stream, decoder);
            QCOMPARE(frames.size(), size_t(1));
            QVERIFY(frames[0].message == Message(Stop{}));
            QCOMPARE(decoder.stats().lengthErrors, uint64_t(1));
            QCOMPARE(decoder.stats().bytesSkipped, uint64_t(7));
        }
        // The largest legal payload is accepted by the framing (the type decides the rest).
        const Bytes payload(kMaxPayloadSize);
        FrameDecoder decoder;
        decodeAll(encodeRawFrame(0x7E, 0, payload.data(), payload.size()), decoder);
        QCOMPARE(decoder.stats().unknownTypes, uint64_t(1));
        QCOMPARE(decoder.stats().lengthErrors, uint64_t(0));
    }

    void garbageBetweenFrames() {
        gs::Rng rng(11);
        Bytes stream;
        size_t garbage = 0;
        const std::vector<Message> samples = sampleMessages();
        for (size_t i = 0; i < samples.size(); ++i) {
            Bytes noise = randomBytes(rng, 1 + rng.below(100));
            for (uint8_t& b : noise)
                if (b == kSync0)
                    b = 0x00; // no false sync, so every noise byte counts as skipped
            garbage += noise.size();
            append(stream, noise);
            append(stream, encode(samples[i], uint16_t(i)));
        }
        FrameDecoder decoder;
        const auto frames = decodeAll(stream, decoder);
        QCOMPARE(frames.size(), samples.size());
        for (size_t i = 0; i < samples.size(); ++i) {
            QCOMPARE(frames[i].seq, uint16_t(i));
            QVERIFY(frames[i].message == samples[i]);
        }
        QCOMPARE(decoder.stats().bytesSkipped, uint64_t(garbage));
        QCOMPARE(decoder.stats().bytesFed, uint64_t(stream.size()));
    }

    void falseHeaderHidingAFrame() {
        // Sync and a plausible length in the noise, then a real frame inside the bytes the
        // false header claims: dropping one byte and searching again finds it.
        Bytes stream = {0x01, kSync0, kSync1, 40, 0, 0x11, 0, 0, kSync0};
        const Bytes real = encode(Play{2, 5}, 77);
        append(stream, real);
        append(stream, Bytes(40, 0x00)); // enough bytes to complete the false frame
        FrameDecoder decoder;
        const auto frames = decodeAll(stream, decoder);
        QCOMPARE(frames.size(), size_t(1));
        QCOMPARE(frames[0].seq, uint16_t(77));
        QVERIFY(frames[0].message == Message(Play{2, 5}));
        QCOMPARE(decoder.stats().crcErrors, uint64_t(1));
    }

    void frameSplitByteByByte() {
        const std::vector<Message> samples = sampleMessages();
        FrameDecoder decoder;
        for (size_t i = 0; i < samples.size(); ++i) {
            const Bytes frame = encode(samples[i], uint16_t(1000 + i));
            for (size_t b = 0; b < frame.size(); ++b) {
                QVERIFY(!decoder.next());
                decoder.feed(&frame[b], 1);
            }
            auto decoded = decoder.next();
            QVERIFY(decoded);
            QCOMPARE(decoded->seq, uint16_t(1000 + i));
            QVERIFY(decoded->message == samples[i]);
        }
        QCOMPARE(decoder.stats().framesOk, uint64_t(samples.size()));
        QCOMPARE(decoder.stats().bytesSkipped, uint64_t(0));
        decoder.feed(nullptr, 0); // a no-op
        QVERIFY(!decoder.next());
    }

    void twoFramesInOneFeed() {
        Bytes stream = encode(SetRefs{ramp(10, 10)}, 1);
        append(stream, encode(Heartbeat{9}, 2));
        FrameDecoder decoder;
        decoder.feed(stream.data(), stream.size());
        QCOMPARE(decoder.pendingFrames(), size_t(2));
        const auto frames = drain(decoder);
        QCOMPARE(frames.size(), size_t(2));
        QVERIFY(frames[0].message == Message(SetRefs{ramp(10, 10)}));
        QVERIFY(frames[1].message == Message(Heartbeat{9}));
        QCOMPARE(frames[1].seq, uint16_t(2));
    }

    void pendingFramesAreBounded() {
        Bytes stream;
        const size_t total = FrameDecoder::kMaxPendingFrames + 100;
        for (size_t i = 0; i < total; ++i)
            appendFrame(stream, Stop{}, uint16_t(i));
        FrameDecoder decoder;
        decoder.feed(stream.data(), stream.size());
        QCOMPARE(decoder.pendingFrames(), FrameDecoder::kMaxPendingFrames);
        QCOMPARE(decoder.stats().framesDropped, uint64_t(100));
        QCOMPARE(decoder.stats().framesOk, uint64_t(total));
        QCOMPARE(decoder.next()->seq, uint16_t(100)); // the oldest were dropped
        decoder.reset();
        QVERIFY(!decoder.next());
        QCOMPARE(decoder.bufferedBytes(), size_t(0));
    }

    void randomBytesWithFramesInterleaved() {
        // 2 MB: random noise (false syncs included) with random valid frames between, fed in
        // random pieces. Every valid frame must come out, in order.
        gs::Rng rng(20240611);
        Bytes stream;
        stream.reserve(2'100'000);
        std::vector<DecodedFrame> expected;
        while (stream.size() < 2'000'000) {
            append(stream, randomBytes(rng, rng.below(600)));
            if (rng.chance(0.05)) // a sync pair right before the frame
                append(stream, Bytes{kSync0, kSync1});
            if (rng.chance(0.05)) { // a frame the link cut short
                Bytes cut = encode(randomMessage(rng), r16(rng));
                cut.resize(1 + rng.below(cut.size() - 1));
                append(stream, cut);
            }
            DecodedFrame frame{r16(rng), randomMessage(rng)};
            appendFrame(stream, frame.message, frame.seq);
            expected.push_back(std::move(frame));
        }
        FrameDecoder decoder;
        std::vector<DecodedFrame> got;
        for (size_t pos = 0; pos < stream.size();) {
            const size_t n = std::min<size_t>(1 + rng.below(4096), stream.size() - pos);
            decoder.feed(stream.data() + pos, n);
            pos += n;
            QVERIFY(decoder.bufferedBytes() < kMaxFrameSize);
            for (auto& frame : drain(decoder))
                got.push_back(std::move(frame));
        }
        const FrameDecoder::Stats stats = decoder.stats();
        qInfo("%zu frames in %zu bytes; crc %llu, length %llu, payload %llu, unknown %llu, "
              "skipped %llu",
              expected.size(), stream.size(), (unsigned long long)stats.crcErrors,
              (unsigned long long)stats.lengthErrors, (unsigned long long)stats.payloadErrors,
              (unsigned long long)stats.unknownTypes, (unsigned long long)stats.bytesSkipped);
        QCOMPARE(got.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i)
            QVERIFY2(got[i] == expected[i], qPrintable(QString("frame %1").arg(i)));
        QCOMPARE(stats.framesOk, uint64_t(expected.size()));
        QCOMPARE(stats.framesDropped, uint64_t(0));
        QCOMPARE(stats.bytesFed, uint64_t(stream.size()));
        QVERIFY(stats.crcErrors > 0); // cut frames and false syncs were met
        QVERIFY(stats.lengthErrors > 0);
    }

    void pureRandomBytes() {
        gs::Rng rng(99);
        const Bytes noise = randomBytes(rng, 1'000'000);
        FrameDecoder decoder;
        size_t frames = 0;
        for (size_t pos = 0; pos < noise.size(); pos += 777) {
            decoder.feed(noise.data() + pos, std::min<size_t>(777, noise.size() - pos));
            frames += drain(decoder).size();
            QVERIFY(decoder.bufferedBytes() < kMaxFrameSize);
        }
        const FrameDecoder::Stats stats = decoder.stats();
        QCOMPARE(stats.bytesFed, uint64_t(noise.size()));
        QCOMPARE(uint64_t(frames), stats.framesOk);
        QVERIFY(stats.bytesSkipped + decoder.bufferedBytes() >= noise.size() - 1000);
    }

    void centidegreeConversion() {
        QCOMPARE(centidegFromDeg(12.345), int16_t(1235));
        QCOMPARE(centidegFromDeg(-0.004), int16_t(0));
        QCOMPARE(centidegFromDeg(-117.0), int16_t(-11700));
        QCOMPARE(centidegFromDeg(1e6), int16_t(32767));
        QCOMPARE(centidegFromDeg(-1e6), int16_t(-32768));
        QCOMPARE(degFromCentideg(-11700), -117.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, centidegFromDeg(std::nan("")));
    }

    void throughputMeasurementWorks() {
        // Speed is machine-dependent and belongs to `gaitstudio-cli bench`; only check that
        // the measurement runs and returns something sensible.
        const double mbps = measureDecoderThroughputMBps(1'000'000, 7);
        qInfo("decoder throughput: %.1f MB/s (1 MB, not asserted)", mbps);
        QVERIFY(mbps > 0.0);
        QCOMPARE(measureDecoderThroughputMBps(0, 7), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestLinkProtocol)
#include "test_link_protocol.moc"
