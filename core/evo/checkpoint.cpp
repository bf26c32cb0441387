// Evolution::saveCheckpoint / Evolution::resume: the full run state as one JSON document.
#include "common/atomic_file.h"
#include "common/error.h"
#include "evo/evo_json.h"
#include "evo/evolution.h"
#include "gait/phenotype_key.h"

namespace gs::evo {

namespace {

constexpr const char* kCheckpointFormat = "gaitstudio-evolution-checkpoint";
constexpr int kCheckpointVersion = 1;

Json individualToJson(const Individual& ind) {
    const gait::Genotype& g = ind.genotype;
    Json genes = g.encoding == gait::Encoding::Discrete ? Json(g.states) : Json::array();
    if (g.encoding == gait::Encoding::Continuous)
        for (double v : g.refs_deg)
            genes.push_back(numberToJson(v));
    return Json{{"id", ind.id},
                {"born", ind.born},
                {"cycle_length", g.cycleLength},
                {"genes", genes},
                {"fitness", fitnessToJson(ind.fitness)}};
}

Individual individualFromJson(const JsonReader& r, const EvolutionConfig& config) {
    Individual ind;
    ind.id = uint64FromJson(r.at("id"));
    ind.born = int64FromJson(r.at("born"));
    ind.genotype =
        gait::makeGenotype(config.encoding, config.rules, config.steps(), config.controlPeriod_s);
    gait::Genotype& g = ind.genotype;
    g.cycleLength = r.integer("cycle_length");
    const bool cycleOk = config.rules.periodic ? g.cycleLength >= 2 && g.cycleLength <= g.steps
                                               : g.cycleLength == g.steps;
    if (!cycleOk)
        r.fail("cycle_length", "inconsistent with the configuration's rules and steps",
               std::to_string(g.cycleLength));
    const JsonReader genes = r.at("genes");
    const size_t expected = static_cast<size_t>(g.steps) * static_cast<size_t>(g.columnWidth());
    if (genes.size() != expected)
        genes.fail("", "expected " + std::to_string(expected) + " genes",
                   std::to_string(genes.size()));
    for (size_t i = 0; i < expected; ++i) {
        const JsonReader gene = genes.at(i);
        if (g.encoding == gait::Encoding::Discrete) {
            g.states[i] = gene.asInteger();
            if (g.states[i] < 0 || g.states[i] >= robot::kLegStateCount)
                gene.fail("", "leg state must be 0..5", std::to_string(g.states[i]));
        } else {
            g.refs_deg[i] = numberFromJson(gene);
        }
    }
    ind.fitness = fitnessFromJson(r.at("fitness"));
    ind.phenotypeKey = gait::phenotypeKey(gait::toGait(g));
    return ind;
}

Json historyToJson(const std::vector<HistoryPoint>& history) {
    Json rows = Json::array();
    for (const HistoryPoint& h : history)
        rows.push_back(Json::array({h.iteration, h.evaluations, numberToJson(h.bestFitness),
                                    numberToJson(h.meanFitness), h.populationSize,
                                    numberToJson(h.bestSpeed_mps)}));
    return rows;
}

std::vector<HistoryPoint> historyFromJson(const JsonReader& r) {
    std::vector<HistoryPoint> history;
    for (size_t i = 0; i < r.size(); ++i) {
        const JsonReader row = r.at(i);
        if (row.size() != 6)
            row.fail("", "expected [iteration, evaluations, best, mean, population, speed]",
                     jsonValueText(row.node()));
        HistoryPoint h;
        h.iteration = int64FromJson(row.at(0));
        h.evaluations = int64FromJson(row.at(1));
        h.bestFitness = numberFromJson(row.at(2));
        h.meanFitness = numberFromJson(row.at(3));
        h.populationSize = row.at(4).asInteger();
        h.bestSpeed_mps = numberFromJson(row.at(5));
        history.push_back(h);
    }
    return history;
}

Json eventsToJson(const EventCounts& e) {
    return Json{{"meetings", e.meetings},
                {"reproductions", e.reproductions},
                {"fights", e.fights},
                {"clones", e.clones},
                {"expected_meetings", e.expectedMeetings},
                {"expected_reproductions", e.expectedReproductions}};
}

EventCounts eventsFromJson(const JsonReader& r) {
    EventCounts e;
    e.meetings = int64FromJson(r.at("meetings"));
    e.reproductions = int64FromJson(r.at("reproductions"));
    e.fights = int64FromJson(r.at("fights"));
    e.clones = int64FromJson(r.at("clones"));
    e.expectedMeetings = r.number("expected_meetings");
    e.expectedReproductions = r.number("expected_reproductions");
    return e;
}

} // namespace

void Evolution::saveCheckpoint(const std::string& path) const {
    Json rng = Json::array();
    for (uint64_t word : state_.rng.s)
        rng.push_back(hexJson(word));
    Json population = Json::array();
    for (const Individual& ind : state_.population)
        population.push_back(individualToJson(ind));
    Json warnings = state_.warnings;
    Json state{{"initialised", state_.initialised},
               {"rng", rng},
               {"next_id", state_.nextId},
               {"iterations", state_.iterations},
               {"evaluations", state_.evaluations},
               {"simulations", state_.simulations},
               {"best_iteration", state_.bestIteration},
               {"failed_evaluations", state_.failedEvaluations},
               {"stop_reason", stopReasonName(state_.stopReason)},
               {"events", eventsToJson(state_.events)},
               {"best", state_.best ? individualToJson(*state_.best) : Json(nullptr)},
               {"population", population},
               {"history", historyToJson(state_.history)},
               {"warnings", warnings}};
    Json cache = Json::array();
    for (const auto& [key, fitness] : cache_.sortedEntries())
        cache.push_back(Json::array({key, fitnessToJson(fitness)}));
    Json doc{{"format", kCheckpointFormat},
             {"version", kCheckpointVersion},
             {"model_key", modelKey()},
             {"config", configToJson(config_)},
             {"state", state},
             {"cache", cache}};
    writeFileAtomically(path, doc.dump() + "\n");
}

Evolution Evolution::resume(const std::string& path, FitnessFactory factory, std::string modelKey) {
    const Json doc = loadJsonFile(path);
    const JsonReader r(doc, path);
    if (r.string("format") != kCheckpointFormat)
        r.fail("format",
               std::string("not an evolution checkpoint (expected \"") + kCheckpointFormat + "\")",
               "\"" + r.string("format") + "\"");
    if (r.integer("version") != kCheckpointVersion)
        r.fail("version", "this Gait Studio reads checkpoint version 1",
               std::to_string(r.integer("version")));
    const std::string savedKey = r.string("model_key");
    if (savedKey != modelKey)
        r.fail("model_key",
               "the checkpoint was made with another model (current \"" + modelKey +
                   "\"); start a new run seeded with its gaits instead",
               "\"" + savedKey + "\"");
    EvolutionConfig config = configFromJson(r.at("config"));

    const JsonReader s = r.at("state");
    EvolutionState state;
    state.initialised = s.boolean("initialised", false);
    const JsonReader rng = s.at("rng");
    if (rng.size() != 4)
        rng.fail("", "expected 4 state words", std::to_string(rng.size()));
    for (size_t i = 0; i < 4; ++i)
        state.rng.s[i] = uint64FromJson(rng.at(i));
    state.nextId = uint64FromJson(s.at("next_id"));
    state.iterations = int64FromJson(s.at("iterations"));
    state.evaluations = int64FromJson(s.at("evaluations"));
    state.simulations = int64FromJson(s.at("simulations"));
    state.bestIteration = int64FromJson(s.at("best_iteration"));
    state.failedEvaluations = int64FromJson(s.at("failed_evaluations"));
    try {
        state.stopReason = stopReasonFromName(s.string("stop_reason"));
    } catch (const std::invalid_argument& e) {
        s.fail("stop_reason", e.what(), s.string("stop_reason"));
    }
    state.events = eventsFromJson(s.at("events"));
    if (!s.at("best").node().is_null())
        state.best = individualFromJson(s.at("best"), config);
    const JsonReader population = s.at("population");
    for (size_t i = 0; i < population.size(); ++i)
        state.population.push_back(individualFromJson(population.at(i), config));
    if (state.initialised && (state.population.empty() || !state.best))
        s.fail("population", "an initialised run needs a population and a best individual");
    state.history = historyFromJson(s.at("history"));
    const JsonReader warnings = s.at("warnings");
    for (size_t i = 0; i < warnings.size(); ++i)
        state.warnings.push_back(warnings.at(i).asString());

    EvaluationCache cache(modelKey);
    const JsonReader entries = r.at("cache");
    for (size_t i = 0; i < entries.size(); ++i) {
        const JsonReader entry = entries.at(i);
        if (entry.size() != 2)
            entry.fail("", "expected [phenotype key, fitness]", jsonValueText(entry.node()));
        cache.insert(entry.at(0).asString(), fitnessFromJson(entry.at(1)));
    }
    return Evolution(std::move(config), std::move(factory), std::move(cache), std::move(state));
}

} // namespace gs::evo
