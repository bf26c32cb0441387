#pragma once
// Gait files (docs/gait-format.md): versioned JSON, validated on load, written atomically.
#include "common/json_util.h"
#include "gait/validation.h"

#include <string>

namespace gs::gait {

inline constexpr const char* kGaitFormat = "gaitstudio-gait";
inline constexpr int kGaitFormatVersion = 1;

/// Reads and validates a gait file. Throws gs::InputError naming the file, key and value.
Gait loadGait(const std::string& path, const JointRanges& ranges = defaultJointRanges());
Gait parseGait(const std::string& jsonText, const std::string& sourceName,
               const JointRanges& ranges = defaultJointRanges());
/// The same from an already parsed document (e.g. a gait embedded in a checkpoint).
Gait gaitFromJson(const Json& document, const std::string& sourceName,
                  const JointRanges& ranges = defaultJointRanges());

/// The document of a gait: all `steps` columns, inactive ones included (lossless).
Json gaitToJson(const Gait& gait);
/// The file text: one line per leg row / reference row, otherwise indented.
std::string gaitToText(const Gait& gait);
/// Validates, then writes atomically (gs::writeFileAtomically).
void saveGait(const Gait& gait, const std::string& path,
              const JointRanges& ranges = defaultJointRanges());

} // namespace gs::gait
