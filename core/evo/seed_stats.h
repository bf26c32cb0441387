#pragma once
// Statistics over the seeds of a campaign (the paper's Fig. 14: mean best fitness ± sd over
// runs against the work done), shared by the CLI's summary and the studio's chart.
#include "evo/result.h"

#include <cstdint>
#include <vector>

namespace gs::evo {

enum class HistoryAxis {
    Evaluations, // HistoryPoint::evaluations (new evaluations; cache answers are no work)
    Iterations,  // HistoryPoint::iteration
};

double historyX(const HistoryPoint& point, HistoryAxis axis);

/// The last point of `history` (ascending x) at or before x; null when there is none yet.
const HistoryPoint* historyAt(const std::vector<HistoryPoint>& history, double x, HistoryAxis axis);

struct SeedStats {
    int runs = 0;            // runs with a finite best at x
    double mean = 0, sd = 0; // of the runs' best fitness so far; sd: sample (n − 1), 0 for one
    double min = 0, max = 0;
    double meanSpeed_mps = 0; // mean speed of those bests
};

/// The best fitness so far of each run at x (historyAt; runs without a point yet or with a
/// non-finite best are left out), summarised over the runs.
SeedStats bestOverSeedsAt(const std::vector<const std::vector<HistoryPoint>*>& runs, double x,
                          HistoryAxis axis);

/// Mean and sample standard deviation of plain values (e.g. the seeds' final best speeds).
SeedStats statsOf(const std::vector<double>& values);

} // namespace gs::evo
