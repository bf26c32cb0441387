#pragma once
// Text helpers the CSV readers share (core/ident's data sets, core/evo's campaign files).
#include <string_view>

namespace gs {

/// `s` without leading and trailing spaces and tabs.
inline std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

/// `s` without a leading UTF-8 byte order mark.
inline std::string_view withoutByteOrderMark(std::string_view s) {
    return s.substr(0, 3) == "\xEF\xBB\xBF" ? s.substr(3) : s;
}

} // namespace gs
