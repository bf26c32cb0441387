#pragma once
// A number of a model file that must lie in a physical range, shared by the robot's and the
// bench's model readers.
#include "common/json_util.h"

#include <string>

namespace gs::sim {

/// r[key] if present (InputError naming key, range and value outside [min, max]), else
/// `fallback`.
inline double boundedNumber(const JsonReader& r, const std::string& key, double fallback,
                            double min, double max, const std::string& unit) {
    if (!r.has(key))
        return fallback;
    const double v = r.number(key);
    if (!(v >= min && v <= max))
        r.fail(key, "must be in [" + jsonValueText(min) + ", " + jsonValueText(max) + "] " + unit,
               jsonValueText(r.node().at(key)));
    return v;
}

} // namespace gs::sim
