#include "ident/score.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gs::ident {

std::vector<double> residualSeries(const Experiment& e, const ExperimentReplay& r,
                                   const std::string& channel) {
    const size_t n = e.table.rows();
    std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
    auto sim = r.simulated.find(channel);
    if (sim == r.simulated.end() || !e.table.has(channel))
        return out;
    const auto& meas = e.table.column(channel);
    const size_t m = std::min({n, sim->second.size(), meas.size()});
    for (size_t i = 0; i < m; ++i)
        out[i] = meas[i] - sim->second[i];
    return out;
}

namespace {

// Keep the two NaNs apart: one in the measurement is a sample not measured (skipped and
// counted), one in the simulation where the measurement has a value is a failed replay.
void countMissingSamples(const Experiment& e, const ExperimentReplay& r, ExperimentScore& s) {
    const size_t n = e.table.rows();
    for (const auto& ch : e.channels) {
        if (!e.table.has(ch))
            continue;
        const auto& meas = e.table.column(ch);
        const auto sim = r.simulated.find(ch);
        for (size_t i = 0; i < n && i < meas.size(); ++i) {
            if (!std::isfinite(meas[i]))
                ++s.skippedSamples;
            else if (sim == r.simulated.end() || i >= sim->second.size() ||
                     !std::isfinite(sim->second[i]))
                s.blewUp = true;
        }
    }
}

// Per-sample distance of the scored channels; eq. 7 sums it, end_position takes the last.
void scoreDistance(const Experiment& e, const ExperimentReplay& r, ExperimentScore& s) {
    const size_t n = e.table.rows();
    std::vector<std::vector<double>> scored;
    for (const auto& ch : e.channels)
        scored.push_back(residualSeries(e, r, ch));
    s.distance.assign(n, std::numeric_limits<double>::quiet_NaN());
    double sum = 0, sumSq = 0;
    int counted = 0;
    for (size_t i = 0; i < n; ++i) {
        double d2 = 0;
        bool any = false;
        for (const auto& res : scored)
            if (std::isfinite(res[i])) {
                d2 += res[i] * res[i];
                any = true;
            }
        if (!any)
            continue;
        s.distance[i] = std::sqrt(d2);
        sum += s.distance[i];
        sumSq += d2;
        ++counted;
    }
    if (e.score == Score::Trajectory) {
        s.error = sum;
    } else {
        s.error = std::numeric_limits<double>::quiet_NaN();
        for (size_t i = n; i-- > 0;)
            if (std::isfinite(s.distance[i])) {
                s.error = s.distance[i];
                break;
            }
    }
    s.rmsDistance = counted ? std::sqrt(sumSq / counted) : 0;
}

// RMS and peak residual of every measured channel the replay simulated.
std::vector<ChannelError> channelErrors(const Experiment& e, const ExperimentReplay& r) {
    std::vector<ChannelError> out;
    for (const auto& [name, values] : e.table.measured) {
        if (!r.simulated.count(name))
            continue;
        const std::vector<double> res = residualSeries(e, r, name);
        ChannelError c;
        c.channel = name;
        c.scored = std::find(e.channels.begin(), e.channels.end(), name) != e.channels.end();
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, ss = 0;
        for (size_t i = 0; i < res.size(); ++i) {
            if (!std::isfinite(res[i]))
                continue;
            ss += res[i] * res[i];
            c.maxAbs = std::max(c.maxAbs, std::abs(res[i]));
            lo = std::min(lo, values[i]);
            hi = std::max(hi, values[i]);
            ++c.samples;
        }
        if (c.samples == 0)
            continue;
        c.rms = std::sqrt(ss / c.samples);
        c.measuredSpan = hi - lo;
        out.push_back(c);
    }
    return out;
}

} // namespace

ExperimentScore scoreExperiment(const Experiment& e, const ExperimentReplay& r) {
    ExperimentScore s;
    s.id = e.id;
    s.score = e.score;
    s.weight = e.weight;
    s.blewUp = r.blewUp;
    countMissingSamples(e, r, s);
    scoreDistance(e, r, s);
    if (s.blewUp || !std::isfinite(s.error))
        s.error = kBlowUpError;
    s.weighted = s.weight * s.error;
    s.channels = channelErrors(e, r);
    return s;
}

} // namespace gs::ident
