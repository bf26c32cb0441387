#include "gait/gait_file.h"
#include "common/atomic_file.h"
#include "common/error.h"

#include <filesystem>
#include <set>

namespace gs::gait {

namespace {

void rejectUnknownKeys(const JsonReader& r, const std::set<std::string>& known) {
    if (!r.node().is_object())
        r.fail("", "expected an object", jsonValueText(r.node()));
    for (const auto& item : r.node().items())
        if (!known.count(item.key()))
            r.fail(item.key(), "unknown key (misspelt?)", jsonValueText(item.value()));
}

Encoding readEncoding(const JsonReader& r) {
    const std::string e = r.string("encoding");
    if (e == "discrete")
        return Encoding::Discrete;
    if (e == "continuous")
        return Encoding::Continuous;
    r.fail("encoding", "must be \"discrete\" or \"continuous\"", "\"" + e + "\"");
}

void readRules(const JsonReader& doc, Gait& g) {
    g.cycleLength = g.steps;
    if (!doc.has("rules"))
        return;
    const JsonReader r = doc.at("rules");
    rejectUnknownKeys(
        r, {"periodic", "cycle_length", "contralateral", "ipsilateral", "ipsilateral_right_only"});
    g.rules.periodic = r.boolean("periodic", false);
    g.rules.contralateral = r.boolean("contralateral", false);
    g.rules.ipsilateral = r.boolean("ipsilateral", false);
    g.rules.ipsilateralRightOnly = r.boolean("ipsilateral_right_only", false);
    if (g.rules.ipsilateralRightOnly && !g.rules.ipsilateral)
        r.fail("ipsilateral_right_only", "needs \"ipsilateral\": true", "true");
    if (g.rules.periodic) {
        g.cycleLength = r.integer("cycle_length");
        if (g.cycleLength < 2 || g.cycleLength > g.steps)
            r.fail("cycle_length", "must be 2..steps (" + std::to_string(g.steps) + ")",
                   std::to_string(g.cycleLength));
    } else if (r.has("cycle_length") && r.integer("cycle_length") != g.steps) {
        r.fail("cycle_length", "only a periodic gait has a cycle length other than steps",
               std::to_string(r.integer("cycle_length")));
    }
}

/// Rows may hold `steps` columns, or (periodic) only the cycle's `cycle_length` columns; the
/// columns past the cycle are then filled by repeating it.
size_t readRowLength(const JsonReader& row, const Gait& g, const char* unit) {
    const size_t n = row.size();
    const size_t steps = static_cast<size_t>(g.steps);
    const size_t cycle = static_cast<size_t>(g.cycleLength);
    if (n == steps || (g.rules.periodic && n == cycle))
        return n;
    std::string expected = std::to_string(steps) + " " + unit + " (steps)";
    if (g.rules.periodic && cycle != steps)
        expected += " or " + std::to_string(cycle) + " (cycle_length)";
    row.fail("", "expected " + expected, std::to_string(n) + " " + unit);
}

void readLegs(const JsonReader& doc, Gait& g) {
    if (doc.has("references_deg"))
        doc.fail("references_deg", "a discrete gait has \"legs\", not references");
    const JsonReader legs = doc.at("legs");
    if (legs.size() != robot::kLegs)
        legs.fail("", "expected 6 rows (legs 1..6)", std::to_string(legs.size()) + " rows");
    for (size_t leg = 0; leg < robot::kLegs; ++leg) {
        const JsonReader row = legs.at(leg);
        const size_t n = readRowLength(row, g, "states");
        auto& out = g.states[leg];
        out.assign(static_cast<size_t>(g.steps), 0);
        for (size_t c = 0; c < n; ++c) {
            const JsonReader cell = row.at(c);
            const int s = cell.asInteger();
            if (s < 0 || s >= robot::kLegStateCount)
                cell.fail("",
                          "leg state must be 0..5 (leg " + std::to_string(leg + 1) + ", step " +
                              std::to_string(c) + ")",
                          std::to_string(s));
            out[c] = s;
        }
        for (size_t c = n; c < out.size(); ++c)
            out[c] = out[c % n];
    }
}

void readReferences(const JsonReader& doc, Gait& g) {
    if (doc.has("legs"))
        doc.fail("legs", "a continuous gait has \"references_deg\", not leg states");
    const JsonReader refs = doc.at("references_deg");
    const size_t n = readRowLength(refs, g, "rows");
    g.refs_deg.assign(static_cast<size_t>(g.steps), robot::JointArray{});
    for (size_t c = 0; c < n; ++c) {
        const JsonReader row = refs.at(c);
        if (row.size() != robot::kJoints)
            row.fail("", "expected 18 references (leg*3 + joint)",
                     std::to_string(row.size()) + " values");
        for (size_t j = 0; j < robot::kJoints; ++j)
            g.refs_deg[c][j] = row.at(j).asNumber();
    }
    for (size_t c = n; c < g.refs_deg.size(); ++c)
        g.refs_deg[c] = g.refs_deg[c % n];
}

std::string stem(const std::string& path) {
    return std::filesystem::path(path).stem().string();
}

} // namespace

Gait gaitFromJson(const Json& document, const std::string& sourceName, const JointRanges& ranges) {
    const JsonReader doc(document, sourceName);
    rejectUnknownKeys(doc, {"format", "version", "name", "notes", "encoding", "control_period_s",
                            "steps", "rules", "legs", "references_deg"});
    const std::string format = doc.string("format");
    if (format != kGaitFormat)
        doc.fail("format", std::string("not a gait file (expected \"") + kGaitFormat + "\")",
                 "\"" + format + "\"");
    const int version = doc.integer("version");
    if (version > kGaitFormatVersion)
        doc.fail("version", "written by a newer Gait Studio (this one reads version 1)",
                 std::to_string(version));
    if (version < 1)
        doc.fail("version", "must be 1", std::to_string(version));

    Gait g;
    g.name = doc.string("name", stem(sourceName));
    g.notes = doc.string("notes", "");
    g.encoding = readEncoding(doc);
    g.controlPeriod_s = doc.positiveNumber("control_period_s");
    g.steps = doc.integer("steps");
    if (g.steps < 1)
        doc.fail("steps", "must be at least 1", std::to_string(g.steps));
    readRules(doc, g);
    if (g.encoding == Encoding::Discrete)
        readLegs(doc, g);
    else
        readReferences(doc, g);
    validateGait(g, sourceName, ranges);
    g.applyRules(); // normalise derived cells of inactive columns (they are never played)
    return g;
}

Gait parseGait(const std::string& jsonText, const std::string& sourceName,
               const JointRanges& ranges) {
    return gaitFromJson(parseJsonText(jsonText, sourceName), sourceName, ranges);
}

Gait loadGait(const std::string& path, const JointRanges& ranges) {
    return gaitFromJson(loadJsonFile(path), path, ranges);
}

Json gaitToJson(const Gait& g) {
    Json doc = Json::object();
    doc["format"] = kGaitFormat;
    doc["version"] = kGaitFormatVersion;
    doc["name"] = g.name;
    doc["notes"] = g.notes;
    doc["encoding"] = encodingName(g.encoding);
    doc["control_period_s"] = g.controlPeriod_s;
    doc["steps"] = g.steps;
    Json rules = Json::object();
    rules["periodic"] = g.rules.periodic;
    if (g.rules.periodic)
        rules["cycle_length"] = g.cycleLength;
    rules["contralateral"] = g.rules.contralateral;
    rules["ipsilateral"] = g.rules.ipsilateral;
    if (g.rules.ipsilateralRightOnly)
        rules["ipsilateral_right_only"] = true;
    doc["rules"] = rules;
    if (g.encoding == Encoding::Discrete) {
        Json legs = Json::array();
        for (const auto& row : g.states)
            legs.push_back(row);
        doc["legs"] = legs;
    } else {
        Json refs = Json::array();
        for (const auto& row : g.refs_deg)
            refs.push_back(row);
        doc["references_deg"] = refs;
    }
    return doc;
}

std::string gaitToText(const Gait& g) {
    const Json doc = gaitToJson(g);
    static const char* order[] = {"format",   "version",          "name",  "notes",
                                  "encoding", "control_period_s", "steps", "rules"};
    std::string out = "{\n";
    for (const char* key : order)
        out += "  \"" + std::string(key) + "\": " + doc.at(key).dump() + ",\n";
    const char* gridKey = g.encoding == Encoding::Discrete ? "legs" : "references_deg";
    out += "  \"" + std::string(gridKey) + "\": [\n";
    const Json& grid = doc.at(gridKey);
    for (size_t i = 0; i < grid.size(); ++i)
        out += "    " + grid[i].dump() + (i + 1 < grid.size() ? ",\n" : "\n");
    out += "  ]\n}\n";
    return out;
}

void saveGait(const Gait& gait, const std::string& path, const JointRanges& ranges) {
    Gait normalised = gait;
    normalised.applyRules();
    validateGait(normalised, path, ranges);
    writeFileAtomically(path, gaitToText(normalised));
}

} // namespace gs::gait
