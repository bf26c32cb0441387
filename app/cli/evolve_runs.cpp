#include "evolve_runs.h"

#include "common/error.h"
#include "evo/seed_stats.h"
#include "evo/stages.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

namespace gs::cli {

namespace {

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ','))
        out.push_back(item);
    return out;
}

uint64_t parseSeed(const std::string& text, const std::string& option, const std::string& all) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        throwInputError("", option, "expected seeds like 1-10 or 1,3,5-7", all);
    try {
        return std::stoull(text);
    } catch (const std::exception&) {
        throwInputError("", option, "seed out of range", all);
    }
}

size_t stageIndex(const std::string& name, const std::string& option, const std::string& all) {
    const auto& presets = evo::stagePresets();
    for (size_t i = 0; i < presets.size(); ++i)
        if (presets[i].name == name)
            return i;
    throwInputError("", option, "unknown stage (1..6, 6c) in", all);
}

} // namespace

std::vector<uint64_t> parseSeedList(const std::string& text, const std::string& option) {
    std::vector<uint64_t> out;
    for (const std::string& item : splitCommas(text)) {
        const size_t dash = item.find('-');
        uint64_t from = 0, to = 0;
        if (dash == std::string::npos) {
            from = to = parseSeed(item, option, text);
        } else {
            from = parseSeed(item.substr(0, dash), option, text);
            to = parseSeed(item.substr(dash + 1), option, text);
        }
        if (to < from)
            throwInputError("", option, "descending range", text);
        if (to - from > 100000)
            throwInputError("", option, "more than 100000 seeds", text);
        for (uint64_t s = from; s <= to; ++s)
            if (std::find(out.begin(), out.end(), s) == out.end())
                out.push_back(s);
    }
    if (out.empty())
        throwInputError("", option, "no seed given", text);
    return out;
}

std::vector<std::string> parseStageList(const std::string& text, const std::string& option) {
    const auto& presets = evo::stagePresets();
    std::vector<std::string> out;
    for (const std::string& item : splitCommas(text)) {
        const size_t dash = item.find('-');
        size_t from = 0, to = 0;
        if (dash == std::string::npos) {
            from = to = stageIndex(item, option, text);
        } else {
            from = stageIndex(item.substr(0, dash), option, text);
            to = stageIndex(item.substr(dash + 1), option, text);
        }
        if (to < from)
            throwInputError("", option, "descending range", text);
        for (size_t i = from; i <= to; ++i)
            if (std::find(out.begin(), out.end(), presets[i].name) == out.end())
                out.push_back(presets[i].name);
    }
    if (out.empty())
        throwInputError("", option, "no stage given", text);
    return out;
}

std::string perRunPath(const std::string& path, const std::string& stage, uint64_t seed) {
    if (path.empty())
        return path;
    const std::filesystem::path p(path);
    const std::string name = p.stem().string() + "-stage" + stage + "-seed" + std::to_string(seed) +
                             p.extension().string();
    return (p.parent_path() / name).string();
}

std::string summaryCsv(const std::vector<FinishedRun>& runs, int64_t step, bool byIterations) {
    const evo::HistoryAxis axis =
        byIterations ? evo::HistoryAxis::Iterations : evo::HistoryAxis::Evaluations;
    int64_t last = 0;
    for (const FinishedRun& r : runs)
        if (!r.result.history.empty())
            last =
                std::max(last, static_cast<int64_t>(evo::historyX(r.result.history.back(), axis)));
    if (step <= 0)
        step = std::max<int64_t>(1, last / 100);
    std::vector<std::string> stages; // in the order of the runs
    for (const FinishedRun& r : runs)
        if (std::find(stages.begin(), stages.end(), r.stage) == stages.end())
            stages.push_back(r.stage);

    std::ostringstream s;
    s.precision(9);
    s << "stage," << (byIterations ? "iteration" : "evaluations")
      << ",runs,mean_best_fitness,sd_best_fitness,min_best_fitness,max_best_fitness,"
         "mean_best_speed_mps\n";
    for (const std::string& stage : stages) {
        std::vector<const std::vector<evo::HistoryPoint>*> histories;
        for (const FinishedRun& r : runs)
            if (r.stage == stage)
                histories.push_back(&r.result.history);
        for (int64_t x = step; x - step < last; x += step) {
            const evo::SeedStats st = evo::bestOverSeedsAt(histories, static_cast<double>(x), axis);
            if (st.runs == 0)
                continue;
            s << stage << "," << x << "," << st.runs << "," << st.mean << "," << st.sd << ","
              << st.min << "," << st.max << "," << st.meanSpeed_mps << "\n";
        }
    }
    return s.str();
}

} // namespace gs::cli
