#pragma once
// Several evolution runs in one call (gaitstudio-cli evolve --seeds 1-10 --stages 2-6): the
// list syntax and the per-run file names (the summary over seeds: evo/campaign_summary.h).
#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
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

/// The stage and seed perRunPath put into a file name: "h-stage6c-seed3.csv" → {"6c", 3}; none
/// when the name does not end in -stageS-seedN (before its extension) or S is not a stage.
struct RunName {
    std::string stage;
    uint64_t seed = 0;
};
std::optional<RunName> parseRunPath(const std::string& path);

/// The summary's rows options, PREFIX + "step" and PREFIX + "by-iteration" (evolve: "--summary-",
/// fig14: "--").
void addSummaryRowOptions(CLI::App* sub, const std::string& prefix, int64_t& step,
                          bool& byIteration);

} // namespace gs::cli
