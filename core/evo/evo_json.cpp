#include "evo/evo_json.h"
#include "gait/gait_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace gs::evo {

Json numberToJson(double v) {
    if (std::isnan(v))
        return "nan";
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    return v;
}

double numberFromJson(const JsonReader& r) {
    const Json& n = r.node();
    if (n.is_string()) {
        const std::string s = n.get<std::string>();
        if (s == "nan")
            return std::numeric_limits<double>::quiet_NaN();
        if (s == "inf")
            return std::numeric_limits<double>::infinity();
        if (s == "-inf")
            return -std::numeric_limits<double>::infinity();
    }
    if (!n.is_number())
        r.fail("", "expected a number", jsonValueText(n));
    return n.get<double>();
}

int64_t int64FromJson(const JsonReader& r) {
    if (!r.node().is_number_integer())
        r.fail("", "expected an integer", jsonValueText(r.node()));
    return r.node().get<int64_t>();
}

uint64_t uint64FromJson(const JsonReader& r) {
    const Json& n = r.node();
    if (n.is_number_unsigned())
        return n.get<uint64_t>();
    if (n.is_string()) {
        const std::string s = n.get<std::string>();
        char* end = nullptr;
        const unsigned long long v = std::strtoull(s.c_str(), &end, 0);
        if (!s.empty() && end && *end == '\0' && s[0] != '-')
            return static_cast<uint64_t>(v);
    }
    r.fail("", "expected an unsigned integer", jsonValueText(n));
}

Json hexJson(uint64_t value) {
    char text[24];
    std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(value));
    return text;
}

Json fitnessToJson(const FitnessResult& f) {
    return Json{{"fitness", numberToJson(f.fitness)},
                {"speed_mps", numberToJson(f.speed_mps)},
                {"distance_m", numberToJson(f.distance_m)},
                {"feasible", f.feasible},
                {"fell", f.fell},
                {"min_support_legs", f.minSupportLegs},
                {"max_torque_nm", numberToJson(f.maxTorque_nm)},
                {"reason", f.reason}};
}

FitnessResult fitnessFromJson(const JsonReader& r) {
    FitnessResult f;
    f.fitness = numberFromJson(r.at("fitness"));
    f.speed_mps = numberFromJson(r.at("speed_mps"));
    f.distance_m = numberFromJson(r.at("distance_m"));
    f.feasible = r.boolean("feasible", false);
    f.fell = r.boolean("fell", false);
    f.minSupportLegs = r.integer("min_support_legs");
    f.maxTorque_nm = numberFromJson(r.at("max_torque_nm"));
    f.reason = r.string("reason", "");
    return f;
}

Json configToJson(const EvolutionConfig& c) {
    Json ranges = Json::array();
    for (const auto& r : c.jointRanges_deg)
        ranges.push_back(Json::array({r.min_deg, r.max_deg}));
    Json seeds = Json::array();
    for (const gait::Gait& g : c.seedGaits)
        seeds.push_back(gait::gaitToJson(g));
    return Json{{"stage", c.stage},
                {"encoding", gait::encodingName(c.encoding)},
                {"rules",
                 {{"periodic", c.rules.periodic},
                  {"contralateral", c.rules.contralateral},
                  {"ipsilateral", c.rules.ipsilateral},
                  {"ipsilateral_right_only", c.rules.ipsilateralRightOnly}}},
                {"max_population", c.maxPopulation},
                {"max_iterations", c.maxIterations},
                {"max_evaluations", c.maxEvaluations},
                {"patience", c.patience},
                {"seed", c.seed},
                {"threads", c.threads},
                {"batch_size", c.batchSize},
                {"cycle_time_s", c.cycleTime_s},
                {"control_period_s", c.controlPeriod_s},
                {"joint_ranges_deg", ranges},
                {"continuous_redraw_probability", c.continuousRedrawProbability},
                {"continuous_mutation_sigma", c.continuousMutationSigma},
                {"seed_gaits", seeds}};
}

EvolutionConfig configFromJson(const JsonReader& r) {
    EvolutionConfig c;
    c.stage = r.string("stage", "");
    const std::string encoding = r.string("encoding");
    if (encoding != "discrete" && encoding != "continuous")
        r.fail("encoding", "must be \"discrete\" or \"continuous\"", "\"" + encoding + "\"");
    c.encoding = encoding == "discrete" ? gait::Encoding::Discrete : gait::Encoding::Continuous;
    const JsonReader rules = r.at("rules");
    c.rules.periodic = rules.boolean("periodic", false);
    c.rules.contralateral = rules.boolean("contralateral", false);
    c.rules.ipsilateral = rules.boolean("ipsilateral", false);
    c.rules.ipsilateralRightOnly = rules.boolean("ipsilateral_right_only", false);
    c.maxPopulation = r.integer("max_population");
    c.maxIterations = int64FromJson(r.at("max_iterations"));
    c.maxEvaluations = int64FromJson(r.at("max_evaluations"));
    c.patience = int64FromJson(r.at("patience"));
    c.seed = uint64FromJson(r.at("seed"));
    c.threads = r.integer("threads");
    c.batchSize = r.integer("batch_size");
    c.cycleTime_s = r.number("cycle_time_s");
    c.controlPeriod_s = r.number("control_period_s");
    const JsonReader ranges = r.at("joint_ranges_deg");
    if (ranges.size() != c.jointRanges_deg.size())
        ranges.fail("", "expected 3 ranges (coxa, femur, tibia)", std::to_string(ranges.size()));
    for (size_t j = 0; j < c.jointRanges_deg.size(); ++j) {
        const JsonReader range = ranges.at(j);
        if (range.size() != 2)
            range.fail("", "expected [min, max]", jsonValueText(range.node()));
        c.jointRanges_deg[j] = {range.at(0).asNumber(), range.at(1).asNumber()};
    }
    c.continuousRedrawProbability = r.number("continuous_redraw_probability");
    c.continuousMutationSigma = r.number("continuous_mutation_sigma");
    const JsonReader seeds = r.at("seed_gaits");
    for (size_t i = 0; i < seeds.size(); ++i)
        c.seedGaits.push_back(gait::gaitFromJson(
            seeds.at(i).node(), r.file() + ": " + seeds.at(i).path(), c.jointRanges_deg));
    validateConfig(c);
    return c;
}

} // namespace gs::evo
