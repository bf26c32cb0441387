#pragma once
// Options of the statistics tests read from the environment (the confusion tables' seeds,
// effects, candidates and thresholds), so that CTest runs one program at several sizes.
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace gs::test {

/// "a,b,,c" -> {a, b, c}; null -> {}.
inline std::vector<std::string> splitList(const char* text) {
    std::vector<std::string> out;
    std::stringstream s(text ? text : "");
    for (std::string item; std::getline(s, item, ',');)
        if (!item.empty())
            out.push_back(item);
    return out;
}

inline int envInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
}

inline double envDouble(const char* name, double fallback) {
    const char* v = std::getenv(name);
    return v ? std::atof(v) : fallback;
}

} // namespace gs::test
