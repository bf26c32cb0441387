#include "common/error.h"
#include "common/input_error_parts.h"

namespace gs {

std::string formatInputError(const std::string& file, const std::string& key,
                             const std::string& message, const std::string& value) {
    std::string out;
    if (!file.empty())
        out += file + ": ";
    if (!key.empty())
        out += key + ": ";
    out += message;
    if (!value.empty())
        out += " (value " + value + ")";
    return out;
}

void throwInputError(const std::string& file, const std::string& key, const std::string& message,
                     const std::string& value) {
    throw InputErrorParts(file, key, message, value);
}

} // namespace gs
