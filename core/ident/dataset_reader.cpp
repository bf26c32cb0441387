// loadDataset: dataset.json (spec "dataset.json") and, through parseExperimentCsv, every
// experiment's CSV. JSON errors name the file and the key path ("experiments[2].setup").
#include "common/atomic_file.h"
#include "common/error.h"
#include "common/json_util.h"
#include "ident/dataset.h"

#include <cmath>
#include <filesystem>
#include <optional>

namespace fs = std::filesystem;

namespace gs::ident {

namespace {

std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "none" : out;
}

/// The "bench" object of a bench experiment (docs/bench-setup.md).
BenchConditions readBenchConditions(const JsonReader& b) {
    if (!b.node().is_object())
        b.fail("", "expected an object", jsonValueText(b.node()));
    BenchConditions c;
    c.mass_kg = b.positiveNumber("mass_kg");
    c.length_m = b.positiveNumber("length_m");
    c.kp = b.number("kp");
    if (c.kp < 0)
        b.fail("kp", "must be zero or positive", jsonValueText(b.node().at("kp")));
    c.vin_v = b.positiveNumber("vin_v");
    c.trajectory = b.string("trajectory", "");
    c.source = b.string("source", "");
    return c;
}

Experiment readExperiment(const JsonReader& e, const fs::path& folder, const CsvSource& csvText,
                          std::vector<std::string>& warnings) {
    Experiment x;
    x.id = e.string("id");
    if (x.id.empty())
        e.fail("id", "must not be empty", jsonValueText(e.node().at("id")));
    x.title = e.string("title", "");
    x.file = e.string("file");
    if (x.file.empty())
        e.fail("file", "must not be empty", jsonValueText(e.node().at("file")));

    const std::string setup = e.string("setup");
    if (auto s = parseSetup(setup))
        x.setup = *s;
    else
        e.fail("setup", "must be \"stand\", \"floor\" or \"bench\"", inQuotes(setup));
    const std::string score = e.string("score");
    if (auto s = parseScore(score))
        x.score = *s;
    else
        e.fail("score", "must be \"trajectory\" or \"end_position\"", inQuotes(score));

    const JsonReader channels = e.at("channels");
    for (size_t j = 0; j < channels.size(); ++j) {
        const JsonReader c = channels.at(j);
        const std::string name = c.asString();
        if (!isKnownMeasuredColumn(name))
            c.fail("",
                   "not a measured column name (q<L>_<J>, foot<L>_x|y|z, trunk_x|y|z, "
                   "trunk_roll|pitch|yaw, acc_x|y, gyro_x|y|z, servo_*)",
                   inQuotes(name));
        for (const auto& earlier : x.channels)
            if (earlier == name)
                c.fail("", "channel listed twice", inQuotes(name));
        x.channels.push_back(name);
    }

    x.weight = e.number("weight");
    if (x.weight < 0)
        e.fail("weight", "must be zero or positive", jsonValueText(e.node().at("weight")));
    x.incomplete = e.boolean("incomplete", false);
    if (x.setup == Setup::Bench)
        x.bench = readBenchConditions(e.at("bench"));

    fs::path csv = fs::path(x.file);
    if (csv.is_relative())
        csv = folder / csv;
    x.path = csv.string();
    const std::optional<std::string> text = csvText(x.path);
    if (!text)
        e.fail("file", "file not found: " + x.path, inQuotes(x.file));

    x.table = parseExperimentCsv(*text, x.path, &warnings, x.incomplete);

    for (size_t j = 0; j < x.channels.size(); ++j) {
        const std::string& name = x.channels[j];
        if (!x.table.has(name)) {
            std::vector<std::string> present;
            for (const auto& col : x.table.columns)
                if (isKnownMeasuredColumn(col))
                    present.push_back(col);
            channels.at(j).fail("",
                                "channel is not a column of " + x.path +
                                    " (its measured columns: " + joined(present) + ")",
                                inQuotes(name));
        }
    }
    return x;
}

void addSemanticWarnings(const Experiment& x, const std::string& jsonPath, size_t index,
                         std::vector<std::string>& warnings) {
    const std::string key = "experiments[" + std::to_string(index) + "]";
    if (x.score == Score::EndPosition) {
        bool hasX = false, hasY = false;
        for (const auto& c : x.channels) {
            hasX = hasX || c == "trunk_x";
            hasY = hasY || c == "trunk_y";
        }
        if (!hasX || !hasY)
            warnings.push_back(formatInputError(
                jsonPath, key + ".channels",
                "score end_position compares trunk_x and trunk_y; the channels do not list "
                "both",
                joined(x.channels)));
    }
    if (x.score == Score::Trajectory && x.channels.empty() && x.weight > 0)
        warnings.push_back(formatInputError(jsonPath, key + ".channels",
                                            "no channels: the experiment scores nothing"));
    for (const auto& c : x.channels) {
        if (!x.table.has(c))
            continue;
        bool any = false;
        for (double v : x.table.column(c))
            any = any || !std::isnan(v);
        if (!any && x.table.rows() > 0)
            warnings.push_back(formatInputError(jsonPath, key + ".channels",
                                                "scored channel has no values in " + x.path,
                                                inQuotes(c)));
    }
    if (x.incomplete)
        warnings.push_back(formatInputError(jsonPath, key,
                                            "experiment " + x.id +
                                                " is marked incomplete (recording stopped "
                                                "early; " +
                                                std::to_string(x.table.rows()) + " rows)"));
}

} // namespace

Dataset loadDataset(const std::string& path) {
    std::error_code ec;
    fs::path given(path);
    fs::path folder, jsonPath;
    if (fs::is_directory(given, ec)) {
        folder = given;
        jsonPath = given / kDatasetFileName;
    } else if (fs::is_regular_file(given, ec)) {
        if (given.extension() == ".csv")
            throwInputError(path, "",
                            "this is an experiment file: open the data set folder or its " +
                                std::string(kDatasetFileName));
        jsonPath = given;
        folder = given.parent_path();
        if (folder.empty())
            folder = ".";
    } else {
        throwInputError(path, "", "no such data set folder or file");
    }
    if (!fs::is_regular_file(jsonPath, ec))
        throwInputError(jsonPath.string(), "",
                        std::string("missing: a data set folder holds ") + kDatasetFileName);

    return parseDataset(readWholeFile(jsonPath.string()), jsonPath.string(), folder.string(),
                        [](const std::string& csvPath) -> std::optional<std::string> {
                            std::error_code ec;
                            if (!fs::is_regular_file(csvPath, ec))
                                return std::nullopt;
                            return readWholeFile(csvPath);
                        });
}

Dataset parseDataset(const std::string& jsonText, const std::string& sourceName,
                     const std::string& folder, const CsvSource& csvText) {
    Dataset ds;
    ds.folder = folder;
    const std::string& jsonFile = sourceName;
    const Json doc = parseJsonText(jsonText, jsonFile);
    const JsonReader root(doc, jsonFile);

    ds.format = root.string("format");
    if (ds.format != kDatasetFormat)
        root.fail("format",
                  std::string("not a measurement data set (expected \"") + kDatasetFormat + "\")",
                  inQuotes(ds.format));
    const JsonReader version = root.at("version");
    const double v = version.asNumber();
    if (v != kDatasetVersion)
        version.fail("", "unsupported version (this build reads version 1)",
                     jsonValueText(version.node()));
    ds.version = kDatasetVersion;
    ds.robot = root.string("robot", "");
    if (ds.robot.empty())
        ds.warnings.push_back(
            formatInputError(jsonFile, "robot", "no robot named (key missing or empty)"));
    ds.description = root.string("description", "");

    const JsonReader experiments = root.at("experiments");
    std::map<std::string, size_t> ids;
    std::map<std::string, size_t> files;
    for (size_t i = 0; i < experiments.size(); ++i) {
        const JsonReader e = experiments.at(i);
        if (!e.node().is_object())
            e.fail("", "expected an object", jsonValueText(e.node()));
        Experiment x = readExperiment(e, fs::path(folder), csvText, ds.warnings);
        if (auto [it, fresh] = ids.emplace(x.id, i); !fresh)
            e.fail("id",
                   "duplicate experiment id (also experiments[" + std::to_string(it->second) + "])",
                   inQuotes(x.id));
        if (auto [it, fresh] = files.emplace(fs::path(x.path).lexically_normal().string(), i);
            !fresh)
            ds.warnings.push_back(formatInputError(
                jsonFile, e.keyPath("file"),
                "same file as experiments[" + std::to_string(it->second) + "]", inQuotes(x.file)));
        addSemanticWarnings(x, jsonFile, i, ds.warnings);
        ds.experiments.push_back(std::move(x));
    }
    if (ds.experiments.empty())
        ds.warnings.push_back(formatInputError(jsonFile, "experiments", "no experiments"));
    return ds;
}

} // namespace gs::ident
