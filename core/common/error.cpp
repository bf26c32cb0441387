#include "common/error.h"
#include "common/input_error_parts.h"

#include <cstdio>

namespace gs {

namespace {

// A key or value read from the input may hold a newline or other control character (a JSON
// key "a\nb" is legal); the message stays one line, so they are shown escaped.
std::string printable(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else if (c == '\t')
            out += "\\t";
        else if (u < 0x20 || u == 0x7f) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", u);
            out += hex;
        } else
            out += c;
    }
    return out;
}

} // namespace

std::string formatInputError(const std::string& file, const std::string& key,
                             const std::string& message, const std::string& value) {
    std::string out;
    if (!file.empty())
        out += printable(file) + ": ";
    if (!key.empty())
        out += printable(key) + ": ";
    out += printable(message);
    if (!value.empty())
        out += " (value " + printable(value) + ")";
    return out;
}

void throwInputError(const std::string& file, const std::string& key, const std::string& message,
                     const std::string& value) {
    throw InputErrorParts(file, key, message, value);
}

} // namespace gs
