#pragma once
// A campaign's summary over seeds (the paper's Fig. 14): per stage, at x = step, 2·step, … new
// evaluations (or iterations), the best fitness so far of each run (its last history point at
// or before x; runs without one yet are left out; bestOverSeedsAt) — mean, sample standard
// deviation, min and max, and the mean speed of those bests. Written by gaitstudio-cli evolve
// --summary and fig14, read by the studio's campaign chart. CSV columns:
// stage,evaluations|iteration,runs,mean_best_fitness,sd_best_fitness,min_best_fitness,
// max_best_fitness,mean_best_speed_mps.
#include "evo/seed_stats.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gs::evo {

/// One run of a campaign: its stage ("1".."6", "6c") and history.
struct StageHistory {
    std::string stage;
    std::vector<HistoryPoint> history;
};

/// The stages of `runs` in the order they first appear.
std::vector<std::string> stagesOf(const std::vector<StageHistory>& runs);

struct SummaryRow {
    std::string stage;
    int64_t x = 0; // new evaluations or iterations (CampaignSummary::axis)
    int runs = 0;
    double mean = 0, sd = 0, min = 0, max = 0;
    double meanSpeed_mps = 0;

    bool operator==(const SummaryRow&) const = default;
};

struct CampaignSummary {
    HistoryAxis axis = HistoryAxis::Evaluations;
    std::vector<SummaryRow> rows; // stage by stage, x ascending within a stage

    /// The stages in the order of the rows.
    std::vector<std::string> stages() const;
    /// The rows of one stage.
    std::vector<SummaryRow> rowsOf(const std::string& stage) const;
};

/// The summary of `runs` (stages in the order they first appear). step <= 0: a hundredth of the
/// largest x reached (at least 1).
CampaignSummary summarizeCampaign(const std::vector<StageHistory>& runs, int64_t step,
                                  HistoryAxis axis);

/// The CSV's column names (the second names the axis: evaluations or iteration).
std::vector<std::string> campaignSummaryHeader(HistoryAxis axis);
/// The CSV text (9 significant digits), as evolve --summary writes it.
std::string campaignSummaryCsv(const CampaignSummary& summary);
/// Parses campaignSummaryCsv's text. Throws gs::InputError naming `sourceName`, the line and
/// column and the offending cell (a wrong header, an unknown stage, a stage whose rows are not
/// together or whose x does not rise, a count below 1, a statistic that is not finite).
CampaignSummary readCampaignSummaryCsv(const std::string& text, const std::string& sourceName);
CampaignSummary loadCampaignSummaryCsv(const std::string& path);

/// True when `firstLine` (without its line break) is a summary's header (either axis).
bool isCampaignSummaryHeader(std::string_view firstLine);

} // namespace gs::evo
