// gaitstudio-cli fig14 HISTORY.csv... --out fig14.csv: the paper's Fig. 14 from a campaign run
// one call per seed (a bench script's history-stageS-seedN.csv files): the summary over seeds
// evolve --summary writes, and per stage the final best and the work to reach 90 % of it.
// The reading, summary and writing are core/evo's (history_csv, campaign_summary,
// campaign_reading).
#include "cli_output.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "evo/campaign_reading.h"
#include "evo/campaign_summary.h"
#include "evo/history_csv.h"
#include "evo/stages.h"
#include "evolve_runs.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>

namespace gs::cli {

namespace {

constexpr double kFraction = 0.9; // the paper's reading: 90 % of each run's final best

struct Fig14Args {
    std::vector<std::string> histories;
    std::string out, stage;
    int64_t step = 0;
    bool byIteration = false;
    bool json = false;
};

struct NamedRun {
    size_t stageIndex = 0;
    uint64_t seed = 0;
    evo::StageHistory run;
};

// Each file's stage (from its name, or --stage) and history, in stage order then seed order.
std::vector<evo::StageHistory> loadRuns(const Fig14Args& a) {
    std::string forced;
    if (!a.stage.empty()) {
        const std::vector<std::string> stages = parseStageList(a.stage, "--stage");
        if (stages.size() != 1)
            throwInputError("", "--stage", "one stage (1..6 or 6c)", a.stage);
        forced = stages.front();
    }
    std::vector<NamedRun> named;
    std::vector<std::filesystem::path> seen;
    for (const std::string& path : a.histories) {
        const std::optional<RunName> name = parseRunPath(path);
        if (!name && forced.empty())
            throwInputError(path, "",
                            "the file name does not say the run's stage: expected "
                            "NAME-stageS-seedN.csv with S 1..6 or 6c (or give --stage S)",
                            std::filesystem::path(path).filename().string());
        const std::filesystem::path canonical = std::filesystem::weakly_canonical(path);
        if (std::find(seen.begin(), seen.end(), canonical) != seen.end())
            throwInputError(path, "", "given twice (each run counts once)");
        seen.push_back(canonical);
        NamedRun r;
        r.run.stage = forced.empty() ? name->stage : forced;
        r.stageIndex = evo::stageIndex(r.run.stage).value_or(0);
        r.seed = name ? name->seed : 0;
        r.run.history = evo::loadHistoryCsv(path);
        if (r.run.history.empty())
            throwInputError(path, "", "no rows after the header (a run that never started?)");
        named.push_back(std::move(r));
    }
    std::stable_sort(named.begin(), named.end(), [](const NamedRun& x, const NamedRun& y) {
        return x.stageIndex != y.stageIndex ? x.stageIndex < y.stageIndex : x.seed < y.seed;
    });
    std::vector<evo::StageHistory> runs;
    for (NamedRun& r : named)
        runs.push_back(std::move(r.run));
    return runs;
}

Json meanOrNull(const evo::SeedStats& s) {
    return s.runs > 0 ? Json(s.mean) : Json(nullptr);
}
Json sdOrNull(const evo::SeedStats& s) {
    return s.runs > 0 ? Json(s.sd) : Json(nullptr);
}

Json stageJson(const evo::StageReading& byEvaluations, const evo::StageReading& byIterations) {
    const std::optional<double> paper = evo::stagePreset(byEvaluations.stage).paperSpeed_mps;
    return {{"stage", byEvaluations.stage},
            {"runs", byEvaluations.runs},
            {"final_best_mean", meanOrNull(byEvaluations.finalBest)},
            {"final_best_sd", sdOrNull(byEvaluations.finalBest)},
            {"final_best_speed_mean_mps", meanOrNull(byEvaluations.finalSpeed)},
            {"evaluations_to_90pct_mean", meanOrNull(byEvaluations.xToFraction)},
            {"evaluations_to_90pct_sd", sdOrNull(byEvaluations.xToFraction)},
            {"iterations_to_90pct_mean", meanOrNull(byIterations.xToFraction)},
            {"paper_speed_mps", paper ? Json(*paper) : Json(nullptr)}};
}

std::string stageText(const evo::StageReading& r) {
    std::ostringstream s;
    s.precision(4);
    s << "stage " << r.stage << ": " << r.runs << " run" << (r.runs == 1 ? "" : "s")
      << ", final best fitness " << r.finalBest.mean << " \u00b1 " << r.finalBest.sd
      << ", 90 % of it after " << r.xToFraction.mean << " \u00b1 " << r.xToFraction.sd
      << " new evaluations";
    if (const std::optional<double> paper = evo::stagePreset(r.stage).paperSpeed_mps)
        s << " (paper: " << *paper << " m/s)";
    s << "\n";
    return s.str();
}

int runFig14(const Fig14Args& a) {
    if (a.step < 0)
        throwInputError("", "--step", "0 (a hundredth of the largest x) or more",
                        std::to_string(a.step));
    const std::vector<evo::StageHistory> runs = loadRuns(a);
    const evo::HistoryAxis axis =
        a.byIteration ? evo::HistoryAxis::Iterations : evo::HistoryAxis::Evaluations;
    const evo::CampaignSummary summary = evo::summarizeCampaign(runs, a.step, axis);
    writeFileAtomically(a.out, evo::campaignSummaryCsv(summary));

    const auto byEvaluations = evo::readCampaign(runs, kFraction, evo::HistoryAxis::Evaluations);
    const auto byIterations = evo::readCampaign(runs, kFraction, evo::HistoryAxis::Iterations);
    Json stages = Json::array();
    std::string human;
    for (size_t i = 0; i < byEvaluations.size(); ++i) {
        stages.push_back(stageJson(byEvaluations[i], byIterations[i]));
        human += stageText(byEvaluations[i]);
    }
    human += "summary over seeds (" + std::to_string(summary.rows.size()) + " rows) written to " +
             a.out + "\n";
    emit(a.json,
         {{"out", a.out},
          {"axis", a.byIteration ? "iteration" : "evaluations"},
          {"histories", runs.size()},
          {"rows", summary.rows.size()},
          {"fraction", kFraction},
          {"stages", stages}},
         human);
    return kExitOk;
}

} // namespace

void addFig14Command(CLI::App& app, std::function<int()>& selected) {
    auto a = std::make_shared<Fig14Args>();
    CLI::App* sub = app.add_subcommand(
        "fig14", "The paper's Fig. 14 from run histories (evolve --history): the summary over "
                 "seeds, and per stage the final best and the evaluations to reach 90 % of it");
    sub->add_option("histories", a->histories,
                    "History CSV files named NAME-stageS-seedN.csv (evolve --history)")
        ->required();
    sub->add_option("--out", a->out, "Summary CSV to write (the format of evolve --summary)")
        ->required();
    sub->add_option("--stage", a->stage,
                    "Take every file as this stage (1..6 or 6c) instead of reading it from the "
                    "file names");
    addSummaryRowOptions(sub, "--", a->step, a->byIteration);
    sub->add_flag("--json", a->json, "One JSON object on stdout");
    sub->callback([a, &selected] { selected = [a] { return runFig14(*a); }; });
}

} // namespace gs::cli
