#pragma once
// Text helpers the readers and the messages share.
#include <sstream>
#include <string>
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

/// `v` in fixed notation with `decimals` digits after the point ("0.25" for 0.25 and 2).
inline std::string fixedDecimals(double v, int decimals) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << v;
    return s.str();
}

} // namespace gs
