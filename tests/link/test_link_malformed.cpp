// The link protocol decoder on malformed input: bad CRC, length and type, truncated and
// oversized frames, garbage between frames (resynchronise, never crash) and seeded random
// bytes (docs/robot-protocol.md).
#include "link_test_support.h"

#include <QTest>

using namespace gs::link;
using namespace gs::link_test;

class TestLinkMalformed : public QObject {
    Q_OBJECT

private slots:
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
};

QTEST_APPLESS_MAIN(TestLinkMalformed)
#include "test_link_malformed.moc"
