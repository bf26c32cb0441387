#include "evolve_runs.h"

#include "common/error.h"
#include "evo/stages.h"

#include <algorithm>
#include <filesystem>
#include <regex>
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
    if (const std::optional<size_t> i = evo::stageIndex(name))
        return *i;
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

void addSummaryRowOptions(CLI::App* sub, const std::string& prefix, int64_t& step,
                          bool& byIteration) {
    sub->add_option(prefix + "step", step,
                    "Evaluations (or iterations) between summary rows (0: a hundredth)");
    sub->add_flag(prefix + "by-iteration", byIteration,
                  "Summary rows per iteration instead of per evaluation count");
}

std::optional<RunName> parseRunPath(const std::string& path) {
    static const std::regex pattern(R"(.*-stage([0-9]+c?)-seed([0-9]{1,19}))");
    std::smatch m;
    const std::string stem = std::filesystem::path(path).stem().string();
    if (!std::regex_match(stem, m, pattern))
        return std::nullopt;
    if (!evo::stageIndex(m[1].str()))
        return std::nullopt;
    try {
        return RunName{m[1].str(), std::stoull(m[2].str())};
    } catch (const std::exception&) {
        return std::nullopt; // a seed beyond 64 bits
    }
}

} // namespace gs::cli
