#include "ident/dataset_text.h"
#include "ident/dataset.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace gs::ident::detail {

namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

} // namespace

CellParse parseCell(std::string_view cell, double& out) {
    std::string_view s = trimmed(cell);
    if (s.empty())
        return CellParse::Empty;
    // Only the plain decimal syntax: [+-] digits [. digits] [(e|E) [+-] digits]. std::from_chars
    // alone would also take "inf", "nan" and "infinity", which are rejected on their own below.
    std::string_view body = s;
    if (body.front() == '+' || body.front() == '-')
        body.remove_prefix(1);
    if (body.empty())
        return CellParse::NotANumber;
    if (!isDigit(body.front()) && body.front() != '.') {
        std::string lower;
        for (char c : body)
            lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
        if (lower == "nan" || lower == "inf" || lower == "infinity" || lower.rfind("nan(", 0) == 0)
            return CellParse::NotFinite;
        return CellParse::NotANumber;
    }
    const char* first = s.data();
    if (*first == '+')
        ++first; // from_chars does not take a leading '+'
    const char* last = s.data() + s.size();
    double value = 0;
    auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
    if (ptr != last)
        return CellParse::NotANumber;
    if (ec == std::errc::result_out_of_range)
        return CellParse::NotFinite;
    if (ec != std::errc() || !std::isfinite(value))
        return CellParse::NotANumber;
    out = value;
    return CellParse::Ok;
}

std::string formatValue(double value) {
    if (value == 0)
        return "0"; // also for -0
    // Plain decimals where they stay short (what a spreadsheet shows), exponents otherwise;
    // either way the shortest digits that read back exactly.
    const double magnitude = std::fabs(value);
    const bool plain = magnitude >= 1e-6 && magnitude < 1e15;
    char buf[64];
    auto [ptr, ec] = plain ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed)
                           : std::to_chars(buf, buf + sizeof buf, value);
    if (ec != std::errc())
        throw std::runtime_error("formatValue: cannot format a number");
    return std::string(buf, ptr);
}

std::string formatTime(double t_s) {
    // Any finite double in fixed notation: up to 309 integer digits, the point, 6 decimals.
    char buf[std::numeric_limits<double>::max_exponent10 + 16];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, t_s, std::chars_format::fixed, 6);
    if (ec != std::errc())
        throw std::runtime_error("formatTime: cannot format a time");
    std::string s(buf, ptr);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0')
            s.pop_back();
        if (s.back() == '.')
            s.pop_back();
    }
    if (s == "-0")
        s = "0";
    return s;
}

double roundedTime(double t_s) {
    double out = 0;
    parseCell(formatTime(t_s), out);
    return out;
}

std::string csvHeaderLine(const std::vector<std::string>& measuredColumns) {
    std::string line = "t";
    for (int j = 0; j < robot::kJoints; ++j)
        line += "," + refColumnName(j);
    for (const auto& name : measuredColumns)
        line += "," + name;
    line += '\n';
    return line;
}

void appendCsvRow(std::string& out, double t_s, const robot::JointArray& refs_deg,
                  const std::vector<double>& measured) {
    out += formatTime(t_s);
    for (double r : refs_deg) {
        out += ',';
        out += formatValue(r);
    }
    for (double v : measured) {
        out += ',';
        if (!std::isnan(v))
            out += formatValue(v);
    }
    out += '\n';
}

} // namespace gs::ident::detail
