#include "evo/campaign_summary.h"

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "evo/csv_rows.h"
#include "evo/stages.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gs::evo {

namespace {

// The axis the text's header names (Evaluations when it names neither: the header check
// then reports it).
HistoryAxis axisOf(std::string_view text) {
    const std::string iterations =
        detail::joinedHeader(campaignSummaryHeader(HistoryAxis::Iterations));
    return withoutByteOrderMark(text).substr(0, iterations.size()) == iterations
               ? HistoryAxis::Iterations
               : HistoryAxis::Evaluations;
}

SummaryRow readRow(const detail::CsvRow& row, const std::vector<std::string>& names,
                   const std::string& source) {
    SummaryRow r;
    r.stage = row.cells[0];
    if (!stageIndex(r.stage))
        throwInputError(source, detail::csvWhere(row, names[0]), "unknown stage (1..6, 6c)",
                        r.stage);
    r.x = detail::csvInteger(row, 1, names, source);
    const int64_t runs = detail::csvInteger(row, 2, names, source);
    if (runs < 1 || runs > 1000000)
        throwInputError(source, detail::csvWhere(row, names[2]), "expected 1 or more runs",
                        row.cells[2]);
    r.runs = static_cast<int>(runs);
    double* stats[] = {&r.mean, &r.sd, &r.min, &r.max, &r.meanSpeed_mps};
    for (size_t c = 3; c < names.size(); ++c) {
        *stats[c - 3] = detail::csvNumber(row, c, names, source);
        if (!std::isfinite(*stats[c - 3]))
            throwInputError(source, detail::csvWhere(row, names[c]), "not a finite number",
                            row.cells[c]);
    }
    return r;
}

} // namespace

std::vector<std::string> campaignSummaryHeader(HistoryAxis axis) {
    return {"stage",
            axis == HistoryAxis::Iterations ? "iteration" : "evaluations",
            "runs",
            "mean_best_fitness",
            "sd_best_fitness",
            "min_best_fitness",
            "max_best_fitness",
            "mean_best_speed_mps"};
}

std::vector<std::string> CampaignSummary::stages() const {
    std::vector<std::string> out;
    for (const SummaryRow& r : rows)
        if (std::find(out.begin(), out.end(), r.stage) == out.end())
            out.push_back(r.stage);
    return out;
}

std::vector<SummaryRow> CampaignSummary::rowsOf(const std::string& stage) const {
    std::vector<SummaryRow> out;
    std::copy_if(rows.begin(), rows.end(), std::back_inserter(out),
                 [&](const SummaryRow& r) { return r.stage == stage; });
    return out;
}

std::vector<std::string> stagesOf(const std::vector<StageHistory>& runs) {
    std::vector<std::string> out;
    for (const StageHistory& r : runs)
        if (std::find(out.begin(), out.end(), r.stage) == out.end())
            out.push_back(r.stage);
    return out;
}

CampaignSummary summarizeCampaign(const std::vector<StageHistory>& runs, int64_t step,
                                  HistoryAxis axis) {
    int64_t last = 0;
    for (const StageHistory& r : runs)
        if (!r.history.empty())
            last = std::max(last, static_cast<int64_t>(historyX(r.history.back(), axis)));
    if (step <= 0)
        step = std::max<int64_t>(1, last / 100);
    CampaignSummary out;
    out.axis = axis;
    for (const std::string& stage : stagesOf(runs)) {
        std::vector<const std::vector<HistoryPoint>*> histories;
        for (const StageHistory& r : runs)
            if (r.stage == stage)
                histories.push_back(&r.history);
        for (int64_t x = step; x - step < last; x += step) {
            const SeedStats st = bestOverSeedsAt(histories, static_cast<double>(x), axis);
            if (st.runs > 0)
                out.rows.push_back(
                    {stage, x, st.runs, st.mean, st.sd, st.min, st.max, st.meanSpeed_mps});
        }
    }
    return out;
}

std::string campaignSummaryCsv(const CampaignSummary& summary) {
    std::ostringstream s;
    s.precision(9);
    s << detail::joinedHeader(campaignSummaryHeader(summary.axis)) << "\n";
    for (const SummaryRow& r : summary.rows)
        s << r.stage << "," << r.x << "," << r.runs << "," << r.mean << "," << r.sd << "," << r.min
          << "," << r.max << "," << r.meanSpeed_mps << "\n";
    return s.str();
}

CampaignSummary readCampaignSummaryCsv(const std::string& text, const std::string& sourceName) {
    CampaignSummary out;
    out.axis = axisOf(text);
    const std::vector<std::string> names = campaignSummaryHeader(out.axis);
    for (const detail::CsvRow& row : detail::readCsvRows(
             text, sourceName, names, "a campaign summary (evolve --summary, fig14 --out)")) {
        SummaryRow r = readRow(row, names, sourceName);
        if (!out.rows.empty() && out.rows.back().stage == r.stage && r.x <= out.rows.back().x)
            throwInputError(sourceName, detail::csvWhere(row, names[1]),
                            "must rise within a stage (the row before has " +
                                std::to_string(out.rows.back().x) + ")",
                            row.cells[1]);
        if (!out.rows.empty() && out.rows.back().stage != r.stage) {
            const std::vector<std::string> seen = out.stages();
            if (std::find(seen.begin(), seen.end(), r.stage) != seen.end())
                throwInputError(sourceName, detail::csvWhere(row, names[0]),
                                "the stage's rows must be together (it came before stage " +
                                    out.rows.back().stage + ")",
                                r.stage);
        }
        out.rows.push_back(std::move(r));
    }
    return out;
}

CampaignSummary loadCampaignSummaryCsv(const std::string& path) {
    return readCampaignSummaryCsv(readWholeFile(path), path);
}

bool isCampaignSummaryHeader(std::string_view firstLine) {
    firstLine = withoutByteOrderMark(firstLine);
    while (!firstLine.empty() && (firstLine.back() == '\r' || firstLine.back() == ' '))
        firstLine.remove_suffix(1);
    for (HistoryAxis axis : {HistoryAxis::Evaluations, HistoryAxis::Iterations})
        if (firstLine == detail::joinedHeader(campaignSummaryHeader(axis)))
            return true;
    return false;
}

} // namespace gs::evo
