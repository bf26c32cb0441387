// libFuzzer target for the link frame decoder (build and run: tests/link/run_fuzz.sh).
//
// 1. The input as a byte stream, fed whole and again in pieces whose sizes come from the
//    input: both must give the same frames and the same stats.
// 2. Every decoded frame re-encoded and decoded again: the same sequence number and message.
// 3. The input (after its first byte, the type id) wrapped in a frame with a correct CRC, so
//    the payload decoders are reached without the fuzzer having to solve CRCs; if it
//    decodes, re-encoding must give back exactly the same bytes (the encoding is canonical).
#include "link/decoder.h"
#include "link/frame.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace gs::link;

namespace {

void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "fuzz_link_decoder: %s\n", what);
        std::abort();
    }
}

std::vector<DecodedFrame> drain(FrameDecoder& decoder) {
    std::vector<DecodedFrame> frames;
    while (auto frame = decoder.next())
        frames.push_back(std::move(*frame));
    check(decoder.bufferedBytes() < kMaxFrameSize, "buffer above one frame after feed");
    return frames;
}

void checkReencodes(const DecodedFrame& frame) {
    const std::vector<uint8_t> bytes = encode(frame.message, frame.seq);
    check(bytes.size() <= kMaxFrameSize, "re-encoded frame above kMaxFrameSize");
    FrameDecoder again;
    again.feed(bytes.data(), bytes.size());
    auto decoded = again.next();
    check(decoded.has_value(), "re-encoded frame does not decode");
    check(*decoded == frame, "re-encoded frame decodes to something else");
    check(!again.next(), "re-encoded frame decodes to two frames");
    check(again.stats().bytesSkipped == 0, "re-encoded frame has skipped bytes");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // 1. Whole (in 2 KiB pieces, so the pending queue never overflows) and in pieces.
    FrameDecoder whole;
    std::vector<DecodedFrame> wholeFrames;
    for (size_t pos = 0; pos < size; pos += 2048) {
        whole.feed(data + pos, size - pos < 2048 ? size - pos : 2048);
        for (auto& frame : drain(whole))
            wholeFrames.push_back(std::move(frame));
    }
    FrameDecoder pieces;
    std::vector<DecodedFrame> pieceFrames;
    for (size_t pos = 0, i = 0; pos < size; ++i) {
        size_t n = 1 + data[i % size] % 64;
        if (n > size - pos)
            n = size - pos;
        pieces.feed(data + pos, n);
        pos += n;
        for (auto& frame : drain(pieces))
            pieceFrames.push_back(std::move(frame));
    }
    check(wholeFrames == pieceFrames, "frames depend on how the stream was split");
    check(whole.stats() == pieces.stats(), "stats depend on how the stream was split");
    const FrameDecoder::Stats stats = whole.stats();
    check(stats.bytesFed == size, "bytesFed");
    check(stats.framesOk == wholeFrames.size(), "framesOk");
    check(stats.framesDropped == 0, "frames dropped");

    // 2. Round trip of what was decoded.
    for (const DecodedFrame& frame : wholeFrames)
        checkReencodes(frame);

    // 3. The payload decoders behind a valid CRC.
    if (size >= 1) {
        const size_t payloadSize = size - 1 > kMaxPayloadSize ? kMaxPayloadSize : size - 1;
        const std::vector<uint8_t> frame = encodeRawFrame(data[0], 0x5A5A, data + 1, payloadSize);
        FrameDecoder decoder;
        decoder.feed(frame.data(), frame.size());
        const FrameDecoder::Stats s = decoder.stats();
        check(s.crcErrors == 0 && s.lengthErrors == 0 && s.bytesSkipped == 0,
              "a well-formed frame was not framed");
        check(s.framesOk + s.payloadErrors + s.unknownTypes == 1, "frame counted once");
        check((s.unknownTypes == 1) == !isKnownMessageType(data[0]), "unknown type");
        if (auto decoded = decoder.next()) {
            check(encode(decoded->message, decoded->seq) == frame, "encoding is not canonical");
            checkReencodes(*decoded);
        }
    }
    return 0;
}
