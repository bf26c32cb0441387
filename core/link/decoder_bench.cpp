#include "link/decoder_bench.h"

#include "common/rng.h"
#include "link/decoder.h"

#include <algorithm>
#include <chrono>
#include <vector>

namespace gs::link {
namespace {

std::vector<uint8_t> makeTraffic(size_t bytes, uint64_t seed) {
    Rng rng(seed);
    std::vector<uint8_t> stream;
    stream.reserve(bytes + kMaxFrameSize);
    uint16_t seq = 0;
    while (stream.size() < bytes) {
        const size_t noise = rng.below(2 * 64);
        for (size_t i = 0; i < noise; ++i)
            stream.push_back(static_cast<uint8_t>(rng.next()));
        Feedback fb;
        fb.robotTime_ms = static_cast<uint32_t>(rng.next());
        for (int16_t& a : fb.angles_cdeg)
            a = static_cast<int16_t>(rng.next());
        fb.flags = static_cast<uint16_t>(rng.next());
        appendFrame(stream, fb, seq++);
    }
    stream.resize(bytes);
    return stream;
}

} // namespace

double measureDecoderThroughputMBps(size_t bytes, uint64_t seed) {
    if (bytes == 0)
        return 0.0;
    const std::vector<uint8_t> stream = makeTraffic(bytes, seed);
    constexpr size_t kPiece = 4096;
    FrameDecoder decoder;
    const auto start = std::chrono::steady_clock::now();
    for (size_t pos = 0; pos < stream.size(); pos += kPiece) {
        decoder.feed(stream.data() + pos, std::min(kPiece, stream.size() - pos));
        while (decoder.next()) {
        }
    }
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    const double seconds = std::max(elapsed.count(), 1e-9);
    return static_cast<double>(bytes) / 1e6 / seconds;
}

} // namespace gs::link
