#include "evo/campaign_reading.h"

#include <cmath>

namespace gs::evo {

namespace {

// The run's final best: its last finite best so far (the best is "best ever", so the last).
const HistoryPoint* finalPoint(const std::vector<HistoryPoint>& history) {
    for (auto it = history.rbegin(); it != history.rend(); ++it)
        if (std::isfinite(it->bestFitness))
            return &*it;
    return nullptr;
}

} // namespace

std::optional<double> xToReachFraction(const std::vector<HistoryPoint>& history, double fraction,
                                       HistoryAxis axis) {
    const HistoryPoint* last = finalPoint(history);
    if (!last)
        return std::nullopt;
    const double target = last->bestFitness - (1 - fraction) * std::fabs(last->bestFitness);
    for (const HistoryPoint& p : history)
        if (std::isfinite(p.bestFitness) && p.bestFitness >= target)
            return historyX(p, axis);
    return historyX(*last, axis);
}

std::vector<StageReading> readCampaign(const std::vector<StageHistory>& runs, double fraction,
                                       HistoryAxis axis) {
    std::vector<StageReading> out;
    for (const std::string& stage : stagesOf(runs))
        out.push_back({stage, 0, {}, {}, {}});
    for (StageReading& reading : out) {
        std::vector<double> best, speed, x;
        for (const StageHistory& r : runs) {
            if (r.stage != reading.stage)
                continue;
            ++reading.runs;
            if (const HistoryPoint* last = finalPoint(r.history)) {
                best.push_back(last->bestFitness);
                speed.push_back(last->bestSpeed_mps);
            }
            if (const std::optional<double> at = xToReachFraction(r.history, fraction, axis))
                x.push_back(*at);
        }
        reading.finalBest = statsOf(best);
        reading.finalSpeed = statsOf(speed);
        reading.xToFraction = statsOf(x);
    }
    return out;
}

} // namespace gs::evo
