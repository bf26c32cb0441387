#include "link/transport/link_stats.h"

#include <algorithm>
#include <cmath>

namespace gs::link {

void RunningStats::add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
}

double RunningStats::stddev() const {
    return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : 0.0;
}

uint32_t SequenceGapCounter::add(uint16_t seq) {
    ++received_;
    if (!started_) {
        started_ = true;
        expected_ = static_cast<uint16_t>(seq + 1);
        return 0;
    }
    if (seq != expected_ && !seqNewer(seq, expected_)) {
        ++old_;
        return 0;
    }
    const uint32_t missing = static_cast<uint16_t>(seq - expected_);
    lost_ += missing;
    expected_ = static_cast<uint16_t>(seq + 1);
    return missing;
}

} // namespace gs::link
