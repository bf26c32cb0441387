#pragma once
// Internal to gs_dataset: locale-independent number text and CSV lines, shared by the
// reader, the writer and the recorder.
#include "common/text.h"
#include "robot/robot.h"

#include <string>
#include <string_view>
#include <vector>

namespace gs::ident::detail {

enum class CellParse { Ok, Empty, NotANumber, NotFinite };

/// `s` without leading and trailing spaces and tabs (common/text.h).
using gs::trimmed;

/// Parses one CSV cell (surrounding spaces/tabs ignored): '.' decimal point, optional sign
/// and exponent, nothing else; "nan"/"inf" are NotFinite, "" is Empty.
CellParse parseCell(std::string_view cell, double& out);

/// Shortest text that reads back to exactly `value` (std::to_chars, no locale): plain
/// decimals for 1e-6 <= |value| < 1e15, an exponent otherwise.
std::string formatValue(double value);
/// Fixed point with up to 6 decimals, trailing zeros trimmed ("0.01", "2").
std::string formatTime(double t_s);
/// The value formatTime(t_s) reads back as.
double roundedTime(double t_s);

/// "t,ref1_1,...,ref6_3[,measured...]\n"
std::string csvHeaderLine(const std::vector<std::string>& measuredColumns);
/// Appends one row; NaN measured values become empty cells.
void appendCsvRow(std::string& out, double t_s, const robot::JointArray& refs_deg,
                  const std::vector<double>& measured);

} // namespace gs::ident::detail
