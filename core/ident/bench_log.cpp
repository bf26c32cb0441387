// Reading bam-layout pendulum logs and turning them into bench experiments (bench_log.h).
#include "ident/bench_log.h"

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "ident/dataset_text.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

namespace gs::ident {

namespace {

/// Python's json module writes NaN, Infinity and -Infinity as bare tokens, which are not JSON.
/// They become the strings "NaN", "Infinity", "-Infinity" so that the reader can name the key.
std::string quoteNonFiniteTokens(const std::string& text) {
    std::string out;
    out.reserve(text.size() + 64);
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (inString) {
            out += ch;
            if (ch == '\\' && i + 1 < text.size())
                out += text[++i];
            else if (ch == '"')
                inString = false;
            continue;
        }
        if (ch == '"') {
            inString = true;
            out += ch;
            continue;
        }
        bool replaced = false;
        for (const char* token : {"-Infinity", "Infinity", "NaN"}) {
            const std::string t(token);
            if (text.compare(i, t.size(), t) == 0) {
                out += "\"" + t + "\"";
                i += t.size() - 1;
                replaced = true;
                break;
            }
        }
        if (!replaced)
            out += ch;
    }
    return out;
}

Json parseLogJson(const std::string& text, const std::string& source) {
    try {
        try {
            return Json::parse(text);
        } catch (const Json::parse_error& first) {
            try {
                return Json::parse(quoteNonFiniteTokens(text));
            } catch (const Json::parse_error&) {
                throwInputError(source, "",
                                "not valid JSON at byte " + std::to_string(first.byte) + ": " +
                                    first.what());
            }
        }
    } catch (const Json::out_of_range& e) { // a number beyond double (1e400)
        throwInputError(source, "", std::string("not valid JSON: ") + e.what());
    }
}

bool isNonFiniteToken(const Json& v) {
    if (!v.is_string())
        return false;
    const std::string& s = v.get_ref<const std::string&>();
    return s == "NaN" || s == "Infinity" || s == "-Infinity";
}

double finiteNumber(const JsonReader& r, const std::string& key) {
    const JsonReader v = r.at(key);
    if (isNonFiniteToken(v.node()))
        v.fail("", "not a finite number", v.node().get<std::string>());
    if (v.node().is_boolean() || !v.node().is_number())
        v.fail("", "expected a number", jsonValueText(v.node()));
    return v.asNumber();
}

double positive(const JsonReader& r, const std::string& key) {
    const double x = finiteNumber(r, key);
    if (!(x > 0))
        r.fail(key, "must be positive", jsonValueText(r.node().at(key)));
    return x;
}

} // namespace

double benchDegrees(double rad) {
    return rad * (180.0 / std::numbers::pi);
}

BenchLog parseBenchLog(const std::string& text, const std::string& source) {
    const Json doc = parseLogJson(text, source);
    const JsonReader root(doc, source);
    if (!doc.is_object())
        root.fail("", "expected a JSON object (a bam bench log)", jsonValueText(doc));

    BenchLog log;
    log.file = source;
    log.mass_kg = positive(root, "mass");
    log.length_m = positive(root, "length");
    log.kp = finiteNumber(root, "kp");
    if (log.kp < 0)
        root.fail("kp", "must be zero or positive", jsonValueText(doc.at("kp")));
    log.vin_v = positive(root, "vin");
    log.trajectory = root.string("trajectory");

    const JsonReader entries = root.at("entries");
    const size_t n = entries.size();
    if (n == 0)
        entries.fail("", "no entries: the log holds no samples");
    log.entries.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const JsonReader e = entries.at(i);
        if (!e.node().is_object())
            e.fail("", "expected an object", jsonValueText(e.node()));
        BenchLog::Entry x;
        x.timestamp_s = finiteNumber(e, "timestamp");
        x.position_rad = finiteNumber(e, "position");
        x.goal_rad = finiteNumber(e, "goal_position");
        {
            const JsonReader te = e.at("torque_enable");
            if (!te.node().is_boolean())
                te.fail("", "expected true or false", jsonValueText(te.node()));
            x.torqueEnable = te.node().get<bool>();
        }
        x.speed_rad_s = finiteNumber(e, "speed");
        x.current_ma = finiteNumber(e, "current");
        x.inputVolts_v = finiteNumber(e, "input_volts");
        x.temp_c = finiteNumber(e, "temp");
        if (i > 0) {
            const double before = log.entries.back().timestamp_s;
            if (!(x.timestamp_s > before))
                e.fail("timestamp",
                       "time must be strictly increasing (entries[" + std::to_string(i - 1) +
                           "].timestamp is " + detail::formatValue(before) + ")",
                       detail::formatValue(x.timestamp_s));
            const double t0 = log.entries.front().timestamp_s;
            if (!(detail::roundedTime(x.timestamp_s - t0) > detail::roundedTime(before - t0)))
                e.fail("timestamp",
                       "closer than 1 us to entries[" + std::to_string(i - 1) +
                           "].timestamp (the measurement format keeps time to 1 us)",
                       detail::formatValue(x.timestamp_s));
        }
        log.entries.push_back(x);
    }
    return log;
}

BenchLog readBenchLog(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throwInputError(path, "", "no such bench log file");
    return parseBenchLog(readWholeFile(path), path);
}

Experiment benchExperiment(const BenchLog& log, const std::string& id) {
    Experiment x;
    x.id = id;
    x.title = log.trajectory + ", kp " + detail::formatValue(log.kp) + ", " +
              detail::formatValue(log.mass_kg) + " kg at " + detail::formatValue(log.length_m) +
              " m";
    x.file = id + ".csv";
    x.setup = Setup::Bench;
    x.score = Score::Trajectory;
    x.channels = {angleColumnName(0)};
    x.weight = 1.0;
    x.bench = BenchConditions{log.mass_kg,    log.length_m,
                              log.kp,         log.vin_v,
                              log.trajectory, std::filesystem::path(log.file).filename().string()};

    ExperimentTable& t = x.table;
    const size_t n = log.entries.size();
    std::vector<double>& q = t.measured[angleColumnName(0)];
    std::vector<double>& enable = t.measured[kBenchTorqueEnable];
    std::vector<double>& speed = t.measured[kBenchSpeed];
    std::vector<double>& current = t.measured[kBenchCurrent];
    std::vector<double>& volts = t.measured[kBenchVolts];
    std::vector<double>& temp = t.measured[kBenchTemp];
    for (auto* column : {&q, &enable, &speed, &current, &volts, &temp})
        column->reserve(n);
    t.t_s.reserve(n);
    t.refs_deg.reserve(n);
    const double t0 = log.entries.front().timestamp_s;
    for (const BenchLog::Entry& e : log.entries) {
        t.t_s.push_back(e.timestamp_s - t0);
        robot::JointArray refs{};
        refs[0] = benchDegrees(e.goal_rad);
        t.refs_deg.push_back(refs);
        q.push_back(benchDegrees(e.position_rad));
        enable.push_back(e.torqueEnable ? 1.0 : 0.0);
        speed.push_back(benchDegrees(e.speed_rad_s));
        current.push_back(e.current_ma / 1000.0);
        volts.push_back(e.inputVolts_v);
        temp.push_back(e.temp_c);
    }
    t.columns = {"t"};
    for (int j = 0; j < robot::kJoints; ++j)
        t.columns.push_back(refColumnName(j));
    t.columns.push_back(angleColumnName(0));
    for (const auto& name : benchMeasuredChannels())
        t.columns.push_back(name);
    return x;
}

Dataset importBenchLogs(const std::vector<std::string>& paths) {
    Dataset ds;
    ds.robot = "sts3215-bench";
    ds.description = "pendulum bench logs imported by gaitstudio-cli import-bench (" +
                     std::to_string(paths.size()) + " logs)";
    std::set<std::string> used;
    for (const std::string& path : paths) {
        const BenchLog log = readBenchLog(path);
        std::string id = std::filesystem::path(path).stem().string();
        for (char& ch : id)
            if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' ||
                  ch == '.'))
                ch = '_';
        if (id.empty())
            id = "log";
        const std::string stem = id;
        for (int k = 2; used.count(id); ++k)
            id = stem + "_" + std::to_string(k);
        used.insert(id);
        ds.experiments.push_back(benchExperiment(log, id));
    }
    return ds;
}

} // namespace gs::ident
