// The link protocol codec on well-formed input: CRCs, frame layout, every message's round
// trip, size limits and the conversions (docs/robot-protocol.md).
#include "link/decoder_bench.h"
#include "link_test_support.h"

#include <QTest>

using namespace gs::link;
using namespace gs::link_test;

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
