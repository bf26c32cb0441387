#include "evo/seed_stats.h"

#include <algorithm>
#include <cmath>

namespace gs::evo {

double historyX(const HistoryPoint& point, HistoryAxis axis) {
    return static_cast<double>(axis == HistoryAxis::Iterations ? point.iteration
                                                               : point.evaluations);
}

const HistoryPoint* historyAt(const std::vector<HistoryPoint>& history, double x,
                              HistoryAxis axis) {
    auto it =
        std::upper_bound(history.begin(), history.end(), x,
                         [axis](double v, const HistoryPoint& p) { return v < historyX(p, axis); });
    return it == history.begin() ? nullptr : &*std::prev(it);
}

namespace {

SeedStats summarise(const std::vector<double>& values, const std::vector<double>& speeds) {
    SeedStats s;
    s.runs = static_cast<int>(values.size());
    if (values.empty())
        return s;
    const double n = static_cast<double>(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        s.mean += values[i] / n;
        if (!speeds.empty())
            s.meanSpeed_mps += speeds[i] / n;
    }
    double ss = 0;
    for (double v : values)
        ss += (v - s.mean) * (v - s.mean);
    s.sd = values.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    s.min = *std::min_element(values.begin(), values.end());
    s.max = *std::max_element(values.begin(), values.end());
    return s;
}

} // namespace

SeedStats bestOverSeedsAt(const std::vector<const std::vector<HistoryPoint>*>& runs, double x,
                          HistoryAxis axis) {
    std::vector<double> fitness, speed;
    for (const std::vector<HistoryPoint>* history : runs) {
        const HistoryPoint* at = history ? historyAt(*history, x, axis) : nullptr;
        if (at && std::isfinite(at->bestFitness)) {
            fitness.push_back(at->bestFitness);
            speed.push_back(at->bestSpeed_mps);
        }
    }
    return summarise(fitness, speed);
}

SeedStats statsOf(const std::vector<double>& values) {
    return summarise(values, {});
}

} // namespace gs::evo
