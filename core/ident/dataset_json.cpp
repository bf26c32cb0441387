#include "ident/dataset_json.h"
#include "common/atomic_file.h"
#include "common/error.h"

#include <cmath>

namespace gs::ident::detail {

namespace {

std::string dumpValue(const OrderedJson& v) {
    return v.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

/// One line: {"a": 1, "b": ["x", "y"]}.
std::string inlineText(const OrderedJson& v) {
    if (v.is_object()) {
        std::string out = "{";
        bool first = true;
        for (const auto& [key, value] : v.items()) {
            out += (first ? "" : ", ") + dumpValue(OrderedJson(key)) + ": " + inlineText(value);
            first = false;
        }
        return out + "}";
    }
    if (v.is_array()) {
        std::string out = "[";
        for (size_t i = 0; i < v.size(); ++i)
            out += (i ? ", " : "") + inlineText(v[i]);
        return out + "]";
    }
    return dumpValue(v);
}

OrderedJson numberJson(double x) {
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15)
        return static_cast<long long>(x);
    return x;
}

} // namespace

OrderedJson experimentEntry(const Experiment& x) {
    OrderedJson e = OrderedJson::object();
    e["id"] = x.id;
    e["title"] = x.title;
    e["file"] = x.file;
    e["setup"] = setupName(x.setup);
    e["score"] = scoreName(x.score);
    e["channels"] = x.channels;
    e["weight"] = numberJson(x.weight);
    if (x.incomplete)
        e["incomplete"] = true;
    if (x.setup == Setup::Bench && x.bench) {
        OrderedJson b = OrderedJson::object();
        b["mass_kg"] = numberJson(x.bench->mass_kg);
        b["length_m"] = numberJson(x.bench->length_m);
        b["kp"] = numberJson(x.bench->kp);
        b["vin_v"] = numberJson(x.bench->vin_v);
        b["trajectory"] = x.bench->trajectory;
        b["source"] = x.bench->source;
        e["bench"] = b;
    }
    return e;
}

OrderedJson newDatasetDocument(const std::string& robot, const std::string& description) {
    OrderedJson doc = OrderedJson::object();
    doc["format"] = kDatasetFormat;
    doc["version"] = kDatasetVersion;
    doc["robot"] = robot;
    doc["description"] = description;
    doc["experiments"] = OrderedJson::array();
    return doc;
}

OrderedJson readDatasetDocument(const std::string& jsonPath) {
    return parseDatasetDocument(readWholeFile(jsonPath), jsonPath);
}

OrderedJson parseDatasetDocument(const std::string& text, const std::string& jsonPath) {
    OrderedJson doc;
    try {
        doc = OrderedJson::parse(text);
    } catch (const OrderedJson::parse_error& e) {
        throwInputError(jsonPath, "",
                        std::string("not valid JSON at byte ") + std::to_string(e.byte) + ": " +
                            e.what());
    }
    if (!doc.is_object())
        throwInputError(jsonPath, "", "expected an object", inlineText(doc).substr(0, 60));
    if (!doc.contains("format") || doc["format"] != kDatasetFormat)
        throwInputError(jsonPath, "format",
                        std::string("not a measurement data set (expected \"") + kDatasetFormat +
                            "\")",
                        doc.contains("format") ? inlineText(doc["format"]) : "missing");
    if (!doc.contains("version") || !doc["version"].is_number() ||
        doc["version"].get<double>() != kDatasetVersion)
        throwInputError(jsonPath, "version", "unsupported version (this build writes version 1)",
                        doc.contains("version") ? inlineText(doc["version"]) : "missing");
    if (!doc.contains("experiments"))
        doc["experiments"] = OrderedJson::array();
    if (!doc["experiments"].is_array())
        throwInputError(jsonPath, "experiments", "expected an array",
                        inlineText(doc["experiments"]).substr(0, 60));
    return doc;
}

void putExperimentEntry(OrderedJson& doc, const Experiment& experiment) {
    OrderedJson entry = experimentEntry(experiment);
    for (auto& e : doc["experiments"]) {
        if (e.is_object() && e.contains("id") && e["id"] == experiment.id) {
            e = std::move(entry);
            return;
        }
    }
    doc["experiments"].push_back(std::move(entry));
}

std::string datasetDocumentText(const OrderedJson& doc) {
    std::string out = "{\n";
    bool first = true;
    for (const auto& [key, value] : doc.items()) {
        out += first ? "" : ",\n";
        first = false;
        out += "  " + dumpValue(OrderedJson(key)) + ": ";
        if (key == "experiments" && value.is_array()) {
            if (value.empty()) {
                out += "[]";
                continue;
            }
            out += "[\n";
            for (size_t i = 0; i < value.size(); ++i)
                out += "    " + inlineText(value[i]) + (i + 1 < value.size() ? ",\n" : "\n");
            out += "  ]";
        } else {
            out += inlineText(value);
        }
    }
    out += "\n}\n";
    return out;
}

} // namespace gs::ident::detail
