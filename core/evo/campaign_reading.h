#pragma once
// The paper's reading of Fig. 14 from a campaign's runs, per stage: the final best over the
// seeds (mean ± sd) and how much work each run needed to come close to its own final best
// ("stages 4–6 reach 90 % of their final best in fewer evaluations than stage 2").
#include "evo/campaign_summary.h"

#include <optional>
#include <string>
#include <vector>

namespace gs::evo {

/// The first x (new evaluations or iterations) at which the run's best so far reached
/// `fraction` of its final best: best ≥ final − (1 − fraction)·|final| (for a positive final
/// best that is fraction·final; a negative one is reached below it, not never). Non-finite
/// bests are passed over; none when the history has no finite best.
std::optional<double> xToReachFraction(const std::vector<HistoryPoint>& history, double fraction,
                                       HistoryAxis axis);

struct StageReading {
    std::string stage;
    int runs = 0;
    SeedStats finalBest;   // over the runs' final best fitness
    SeedStats finalSpeed;  // over the speeds of those bests (m/s)
    SeedStats xToFraction; // over the runs' xToReachFraction (runs without one left out)
};

/// One reading per stage, in the order the stages first appear in `runs`.
std::vector<StageReading> readCampaign(const std::vector<StageHistory>& runs, double fraction,
                                       HistoryAxis axis);

} // namespace gs::evo
