#pragma once
// Internal to gs_dataset: writing dataset.json, shared by saveDataset and the recorder.
#include "ident/dataset.h"

#include <nlohmann/json.hpp>
#include <string>

namespace gs::ident::detail {

using OrderedJson = nlohmann::ordered_json;

/// {"id", "title", "file", "setup", "score", "channels", "weight"[, "incomplete": true]}
OrderedJson experimentEntry(const Experiment& experiment);

/// A new document: format, version, robot, description, experiments (empty).
OrderedJson newDatasetDocument(const std::string& robot, const std::string& description);

/// Reads an existing dataset.json keeping every key (and its order) for rewriting; checks
/// format and version. Throws gs::InputError naming the file and key.
OrderedJson readDatasetDocument(const std::string& jsonPath);
/// The same from the text; `sourceName` names it in messages.
OrderedJson parseDatasetDocument(const std::string& text, const std::string& sourceName);

/// Replaces the entry with the same id (keeping its position) or appends it.
void putExperimentEntry(OrderedJson& doc, const Experiment& experiment);

/// Pretty text: top-level keys one per line, each experiment on one line.
std::string datasetDocumentText(const OrderedJson& doc);

} // namespace gs::ident::detail
