#include "project.h"

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/resources.h"
#include "evo/evo_json.h"
#include "gait/gait_file.h"

#include <filesystem>

namespace gs::studio {

namespace fs = std::filesystem;

bool Project::operator==(const Project& o) const {
    return name == o.name && sim::modelToJson(model) == sim::modelToJson(o.model) &&
           gaits == o.gaits && currentGait == o.currentGait && datasets == o.datasets &&
           evolution == o.evolution && identification == o.identification;
}

Project defaultProject() {
    Project p;
    p.name = "Ragno";
    p.model = sim::defaultModel();
    for (const char* file : {"gaits/hand-tripod.json", "gaits/crawl.json"})
        p.gaits.push_back(gait::loadGait(resourcePath(file)));
    return p;
}

namespace {

Json historyToJson(const std::vector<evo::HistoryPoint>& history) {
    Json rows = Json::array();
    for (const evo::HistoryPoint& h : history)
        rows.push_back({h.iteration, h.evaluations, evo::numberToJson(h.bestFitness),
                        evo::numberToJson(h.meanFitness), h.populationSize,
                        evo::numberToJson(h.bestSpeed_mps)});
    return rows;
}

std::vector<evo::HistoryPoint> historyFromJson(const JsonReader& rows) {
    std::vector<evo::HistoryPoint> out;
    for (size_t i = 0; i < rows.size(); ++i) {
        const JsonReader row = rows.at(i);
        if (row.size() != 6)
            row.fail("", "a history row has 6 numbers: iteration, evaluations, best, mean, "
                         "population, best speed");
        evo::HistoryPoint h;
        h.iteration = evo::int64FromJson(row.at(size_t(0)));
        h.evaluations = evo::int64FromJson(row.at(1));
        h.bestFitness = evo::numberFromJson(row.at(2));
        h.meanFitness = evo::numberFromJson(row.at(3));
        h.populationSize = row.at(4).asInteger();
        h.bestSpeed_mps = evo::numberFromJson(row.at(5));
        out.push_back(h);
    }
    return out;
}

Json crossEngineToJson(const evaluation::CrossEngineCheck& c) {
    return {{"done", c.done},
            {"engine", sim::engineName(c.engine)},
            {"speed_mps", evo::numberToJson(c.speed_mps)},
            {"difference", evo::numberToJson(c.difference)},
            {"flagged", c.flagged},
            {"note", c.note}};
}

evaluation::CrossEngineCheck crossEngineFromJson(const JsonReader& n) {
    evaluation::CrossEngineCheck c;
    c.done = n.boolean("done", false);
    c.engine = sim::parseEngine(n.string("engine", "ode"), n.file() + ": " + n.keyPath("engine"));
    c.speed_mps = evo::numberFromJson(n.at("speed_mps"));
    c.difference = evo::numberFromJson(n.at("difference"));
    c.flagged = n.boolean("flagged", false);
    c.note = n.string("note", "");
    return c;
}

Json evolutionToJson(const EvolutionRecord& r) {
    return {{"label", r.label},
            {"engine", sim::engineName(r.engine)},
            {"cross_engine", crossEngineToJson(r.crossEngine)},
            {"stage", r.stage},
            {"seed", r.seed},
            {"max_population", r.maxPopulation},
            {"cycle_time_s", r.cycleTime_s},
            {"evaluations", r.evaluations},
            {"stop_reason", r.stopReason},
            {"best_speed_mps", evo::numberToJson(r.bestSpeed_mps)},
            {"best_fitness", evo::numberToJson(r.bestFitness)},
            {"best_feasible", r.bestFeasible},
            {"best_gait", gait::gaitToJson(r.best)},
            {"history", historyToJson(r.history)}};
}

EvolutionRecord evolutionFromJson(const JsonReader& n) {
    EvolutionRecord r;
    r.label = n.string("label", "");
    r.stage = n.string("stage", "");
    r.seed = evo::uint64FromJson(n.at("seed"));
    r.maxPopulation = n.integer("max_population");
    r.cycleTime_s = n.positiveNumber("cycle_time_s");
    r.evaluations = evo::int64FromJson(n.at("evaluations"));
    r.stopReason = n.string("stop_reason", "");
    r.bestSpeed_mps = evo::numberFromJson(n.at("best_speed_mps"));
    r.bestFitness = evo::numberFromJson(n.at("best_fitness"));
    r.bestFeasible = n.boolean("best_feasible", false);
    r.best = gait::gaitFromJson(n.at("best_gait").node(), n.file() + ": " + n.keyPath("best_gait"));
    r.history = historyFromJson(n.at("history"));
    // Projects written before the cross-engine check: ODE, not checked.
    r.engine = sim::parseEngine(n.string("engine", "ode"), n.file() + ": " + n.keyPath("engine"));
    if (n.has("cross_engine"))
        r.crossEngine = crossEngineFromJson(n.at("cross_engine"));
    return r;
}

Json identificationToJson(const IdentificationRecord& r, const std::string& folder) {
    Json params = Json::array(); // an array keeps the order of the estimates
    for (const auto& [name, value] : r.parameters)
        params.push_back({{"name", name}, {"value", evo::numberToJson(value)}});
    std::error_code ec;
    const fs::path rel = fs::relative(r.dataset, folder, ec);
    const bool inside = !ec && !rel.empty() && *rel.begin() != "..";
    return {{"dataset", inside ? rel.string() : r.dataset},
            {"effects", r.effects},
            {"parameters", params},
            {"error_before", evo::numberToJson(r.errorBefore)},
            {"error_after", evo::numberToJson(r.errorAfter)}};
}

std::string resolve(const std::string& path, const std::string& folder) {
    const fs::path p(path);
    return p.is_absolute() || folder.empty() ? path
                                             : (fs::path(folder) / p).lexically_normal().string();
}

IdentificationRecord identificationFromJson(const JsonReader& n, const std::string& folder) {
    IdentificationRecord r;
    r.dataset = resolve(n.string("dataset"), folder);
    const JsonReader effects = n.at("effects");
    for (size_t i = 0; i < effects.size(); ++i)
        r.effects.push_back(effects.at(i).asString());
    const JsonReader params = n.at("parameters");
    for (size_t i = 0; i < params.size(); ++i)
        r.parameters.emplace_back(params.at(i).string("name"),
                                  evo::numberFromJson(params.at(i).at("value")));
    r.errorBefore = evo::numberFromJson(n.at("error_before"));
    r.errorAfter = evo::numberFromJson(n.at("error_after"));
    return r;
}

} // namespace

Project parseProject(const std::string& text, const std::string& source,
                     const std::string& folder) {
    const Json doc = parseJsonText(text, source);
    const JsonReader root(doc, source);
    if (!doc.is_object())
        root.fail("", "a project file must be a JSON object");
    if (root.string("format") != kProjectFormat)
        root.fail("format",
                  std::string("not a Gait Studio project (expected \"") + kProjectFormat + "\")",
                  jsonValueText(doc["format"]));
    const int version = root.integer("version");
    if (version > kProjectVersion)
        root.fail("version", "written by a newer Gait Studio", std::to_string(version));
    if (version < 1)
        root.fail("version", "must be 1", std::to_string(version));
    Project p;
    p.name = root.string("name", "Untitled");
    p.model = sim::parseModel(root.at("model").node().dump(), source + ": model");
    const JsonReader gaits = root.at("gaits");
    for (size_t i = 0; i < gaits.size(); ++i)
        p.gaits.push_back(
            gait::gaitFromJson(gaits.at(i).node(), source + ": gaits[" + std::to_string(i) + "]"));
    if (p.gaits.empty())
        root.fail("gaits", "a project needs at least one gait");
    p.currentGait = root.integer("current_gait", 0);
    if (p.currentGait < 0 || p.currentGait >= int(p.gaits.size()))
        root.fail("current_gait", "must index a gait", std::to_string(p.currentGait));
    if (root.has("datasets")) {
        const JsonReader ds = root.at("datasets");
        for (size_t i = 0; i < ds.size(); ++i)
            p.datasets.push_back(resolve(ds.at(i).asString(), folder));
    }
    if (root.has("evolution")) {
        const JsonReader ev = root.at("evolution");
        for (size_t i = 0; i < ev.size(); ++i)
            p.evolution.push_back(evolutionFromJson(ev.at(i)));
    }
    if (root.has("identification")) {
        const JsonReader id = root.at("identification");
        for (size_t i = 0; i < id.size(); ++i)
            p.identification.push_back(identificationFromJson(id.at(i), folder));
    }
    return p;
}

Project loadProject(const std::string& path) {
    const std::string folder = fs::absolute(path).parent_path().string();
    return parseProject(readWholeFile(path), path, folder);
}

std::string projectToText(const Project& p, const std::string& folder) {
    Json doc = {{"format", kProjectFormat}, {"version", kProjectVersion}, {"name", p.name}};
    doc["model"] = Json::parse(sim::modelToJson(p.model));
    doc["gaits"] = Json::array();
    for (const gait::Gait& g : p.gaits)
        doc["gaits"].push_back(gait::gaitToJson(g));
    doc["current_gait"] = p.currentGait;
    doc["datasets"] = Json::array();
    for (const std::string& d : p.datasets) {
        std::error_code ec;
        const fs::path rel = fs::relative(d, folder, ec);
        const bool inside = !ec && !rel.empty() && *rel.begin() != "..";
        doc["datasets"].push_back(inside ? rel.string() : d);
    }
    doc["evolution"] = Json::array();
    for (const EvolutionRecord& r : p.evolution)
        doc["evolution"].push_back(evolutionToJson(r));
    doc["identification"] = Json::array();
    for (const IdentificationRecord& r : p.identification)
        doc["identification"].push_back(identificationToJson(r, folder));
    return doc.dump(2) + "\n";
}

void saveProject(const Project& p, const std::string& path) {
    const std::string folder = fs::absolute(path).parent_path().string();
    writeFileAtomically(path, projectToText(p, folder));
}

} // namespace gs::studio
