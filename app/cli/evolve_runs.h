#pragma once
// Several evolution runs in one call (gaitstudio-cli evolve --seeds 1-10 --stages 2-6): the
// list syntax, the per-run file names and the summary over seeds (the paper's Fig. 14).
#include "evo/result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gs::cli {

/// "1-10", "1,3,5-7": ascending order as written, duplicates removed. Throws gs::InputError
/// naming `option`.
std::vector<uint64_t> parseSeedList(const std::string& text, const std::string& option);
/// "2-6", "1,3", "5-6c": stage names in the presets' order ("1".."6", "6c").
std::vector<std::string> parseStageList(const std::string& text, const std::string& option);

/// "best.json" → "best-stage6-seed3.json" (an empty path stays empty).
std::string perRunPath(const std::string& path, const std::string& stage, uint64_t seed);

struct FinishedRun {
    std::string stage;
    uint64_t seed = 0;
    evo::EvolutionResult result;
};

/// The summary over seeds, per stage: for x = step, 2·step, … (evaluations, or iterations when
/// byIterations) the best fitness so far of each run (its last history point at or before x;
/// runs without one yet are left out; evo::bestOverSeedsAt) — mean, sample standard deviation,
/// min and max, and the mean speed of those bests. Evaluations are new ones (cache misses). step 0:
/// a hundredth of the largest x reached (at least 1). Columns:
/// stage,evaluations|iteration,runs,mean_best_fitness,sd_best_fitness,
/// min_best_fitness,max_best_fitness,mean_best_speed_mps.
std::string summaryCsv(const std::vector<FinishedRun>& runs, int64_t step, bool byIterations);

} // namespace gs::cli
