#pragma once
// Link statistics the client keeps (plain C++, no Qt): timing of the SET_REFS stream, rate and
// timing of FEEDBACK, round-trip times, frames lost (gaps in the robot's sequence numbers) and
// the decoder's error counts.
#include "link/decoder.h"

#include <cstdint>
#include <limits>

namespace gs::link {

/// Count, mean, standard deviation and extremes of a series (Welford's method).
class RunningStats {
public:
    void add(double x);
    void clear() { *this = RunningStats(); }
    uint64_t count() const { return n_; }
    double mean() const { return n_ ? mean_ : 0.0; }
    double stddev() const;
    double min() const { return n_ ? min_ : 0.0; }
    double max() const { return n_ ? max_ : 0.0; }

private:
    uint64_t n_ = 0;
    double mean_ = 0, m2_ = 0;
    double min_ = std::numeric_limits<double>::infinity();
    double max_ = -std::numeric_limits<double>::infinity();
};

/// Counts frames lost from the peer's sequence numbers (+1 per frame, wrapping at 65536).
/// A sequence number that is not newer (RFC 1982) than the last one is counted as old and
/// does not move the expectation.
class SequenceGapCounter {
public:
    /// Returns the number of frames missing before `seq` (0 when it is the expected one).
    uint32_t add(uint16_t seq);
    void restart() { started_ = false; }
    uint64_t received() const { return received_; }
    uint64_t lost() const { return lost_; }
    uint64_t old() const { return old_; }

private:
    bool started_ = false;
    uint16_t expected_ = 0;
    uint64_t received_ = 0, lost_ = 0, old_ = 0;
};

/// True if `a` is newer than `b` in 16-bit serial-number arithmetic (RFC 1982).
inline bool seqNewer(uint16_t a, uint16_t b) {
    const uint16_t d = static_cast<uint16_t>(a - b);
    return d != 0 && d < 0x8000;
}

struct LinkStatistics {
    // The SET_REFS stream (host side): intervals between consecutive sends.
    uint64_t refsSent = 0;
    RunningStats refInterval_ms;
    double nominalPeriod_ms = 100;
    double maxRefDeviation_ms = 0; // largest |interval - nominal|
    // FEEDBACK as received.
    uint64_t feedbackFrames = 0;
    RunningStats feedbackInterval_ms; // host arrival times
    double feedbackRate_hz = 0;       // frames / time between the first and the last
    // Round trips: a command (or UPLOAD_*, STATUS_REQUEST) to its answer.
    RunningStats rtt_ms;
    // Everything the robot sent.
    uint64_t framesReceived = 0;
    uint64_t framesLost = 0; // gaps in the robot's sequence numbers
    uint64_t framesOld = 0;  // duplicates or out of order
    uint64_t bytesSent = 0, bytesReceived = 0;
    FrameDecoder::Stats decoder; // CRC failures, skipped bytes, ...
    uint64_t resyncs = 0;        // rescans after a false frame header held the decoder up

    double refJitter_ms() const { return refInterval_ms.stddev(); }
};

} // namespace gs::link
