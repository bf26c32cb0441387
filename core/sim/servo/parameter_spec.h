#pragma once
// A servo or friction parameter as files, identification and messages name it.
#include <string>

namespace gs::sim::servo {

struct ParameterSpec {
    std::string name;
    std::string unit;
    double defaultValue = 0;
    double min = 0;
    double max = 0;
    std::string meaning;
};

} // namespace gs::sim::servo
