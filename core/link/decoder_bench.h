#pragma once
// Decoder throughput, for `gaitstudio-cli bench` (not a test: speed depends on the machine).
#include <cstddef>
#include <cstdint>

namespace gs::link {

/// Builds `bytes` bytes of seeded random noise with valid FEEDBACK frames interleaved (about
/// half of the bytes), feeds them to a FrameDecoder in 4 KiB pieces, takes every frame, and
/// returns the throughput in MB/s (1 MB = 10^6 bytes). Generating the input is not timed.
/// Returns 0 for bytes == 0.
double measureDecoderThroughputMBps(size_t bytes, uint64_t seed);

} // namespace gs::link
