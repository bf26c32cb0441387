// Reading one experiment CSV (spec "Experiment CSV"). Every error names the file, the true
// line number (comment and blank lines count), the column and the offending cell.
#include "common/csv_lines.h"
#include "common/error.h"
#include "ident/dataset.h"
#include "ident/dataset_text.h"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string_view>

namespace gs::ident {

namespace {

enum class Role { Time, Ref, Measured, Ignored };

struct ColumnRole {
    Role role = Role::Ignored;
    int ref = -1;                          // joint index for Role::Ref
    std::vector<double>* values = nullptr; // for Role::Measured
};

int refIndexOf(const std::string& name) {
    for (int j = 0; j < robot::kJoints; ++j)
        if (name == refColumnName(j))
            return j;
    return -1;
}

using Warn = std::function<void(const std::string&)>;

// The header: each column's role (time, reference, measured or ignored), the table's kept
// columns; `seen` maps each name to its column.
std::vector<ColumnRole> readHeader(const std::vector<std::string>& header, int headerNo,
                                   const std::string& source, ExperimentTable& table,
                                   std::map<std::string, size_t>& seen, const Warn& warn) {
    if (header.size() == 1 && header[0].find(';') != std::string::npos)
        throwInputError(source, "line " + std::to_string(headerNo),
                        "the header is separated by ';': the format separates cells with ','",
                        shortenedCell(header[0]));
    std::vector<ColumnRole> roles(header.size());
    for (size_t c = 0; c < header.size(); ++c) {
        const std::string& name = header[c];
        if (name.empty())
            throwInputError(source, csvPlace(headerNo, std::to_string(c + 1)), "empty column name");
        auto [it, fresh] = seen.emplace(name, c);
        if (!fresh)
            throwInputError(source, csvPlace(headerNo, name),
                            "duplicate column (also column " + std::to_string(it->second + 1) + ")",
                            name);
        if (name == "t") {
            roles[c].role = Role::Time;
        } else if (int j = refIndexOf(name); j >= 0) {
            roles[c] = {Role::Ref, j, nullptr};
        } else if (isKnownMeasuredColumn(name)) {
            roles[c] = {Role::Measured, -1, &table.measured[name]};
        } else {
            warn(formatInputError(source, csvPlace(headerNo, name),
                                  "unknown column, ignored (measured columns are q<L>_<J>, "
                                  "foot<L>_x|y|z, trunk_x|y|z, trunk_roll|pitch|yaw, acc_x|y, "
                                  "gyro_x|y|z, servo_* of the bench setup)"));
            continue;
        }
        table.columns.push_back(name);
    }
    if (!seen.count("t"))
        throwInputError(source, csvPlace(headerNo, "t"), "required column missing from the header");
    for (int j = 0; j < robot::kJoints; ++j)
        if (!seen.count(refColumnName(j)))
            throwInputError(source, csvPlace(headerNo, refColumnName(j)),
                            "required column missing from the header (all 18 ref<L>_<J> are "
                            "required)");
    return roles;
}

// One cell's value; an empty measured cell is NaN ("not measured here").
double readCell(const std::string& cell, const ColumnRole& role, int lineNo,
                const std::string& column, const std::string& source) {
    double value = std::numeric_limits<double>::quiet_NaN();
    switch (detail::parseCell(cell, value)) {
    case detail::CellParse::Ok:
        return value;
    case detail::CellParse::Empty:
        if (role.role != Role::Measured)
            throwInputError(source, csvPlace(lineNo, column),
                            "empty cell: t and the 18 ref columns need a value in every row");
        return std::numeric_limits<double>::quiet_NaN();
    case detail::CellParse::NotFinite:
        throwInputError(source, csvPlace(lineNo, column),
                        role.role == Role::Measured
                            ? "not a finite number (leave the cell empty for \"not measured "
                              "here\")"
                            : "not a finite number",
                        shortenedCell(cell));
    case detail::CellParse::NotANumber:
        break;
    }
    throwInputError(source, csvPlace(lineNo, column),
                    "not a number ('.' is the decimal point, no thousands separators)",
                    shortenedCell(cell));
}

void checkCellCount(const std::vector<std::string>& cells, const std::vector<std::string>& header,
                    int lineNo, int headerNo, const std::string& source) {
    if (cells.size() < header.size())
        throwInputError(source, csvPlace(lineNo, header[cells.size()]),
                        "missing cell: the row has " + std::to_string(cells.size()) +
                            " cells, the header (line " + std::to_string(headerNo) + ") has " +
                            std::to_string(header.size()));
    if (cells.size() > header.size())
        throwInputError(source, csvPlace(lineNo, std::to_string(header.size() + 1)),
                        "extra cell: the header (line " + std::to_string(headerNo) + ") has " +
                            std::to_string(header.size()) +
                            " columns (a decimal comma? '.' is the decimal point)",
                        shortenedCell(cells[header.size()]));
}

void warnAboutEmptyTable(const ExperimentTable& table, int headerNo, const std::string& source,
                         const Warn& warn) {
    if (table.t_s.empty())
        warn(formatInputError(
            source, "", "no data rows after the header (line " + std::to_string(headerNo) + ")"));
    for (const auto& [name, values] : table.measured) {
        bool any = false;
        for (double v : values)
            any = any || !std::isnan(v);
        if (!any && !values.empty())
            warn(formatInputError(source, "column " + name, "no values (every cell empty)"));
    }
}

} // namespace

ExperimentTable parseExperimentCsv(const std::string& textIn, const std::string& source,
                                   std::vector<std::string>* warnings,
                                   bool tolerateTruncatedLastLine) {
    const Warn warn = [&](const std::string& message) {
        if (warnings)
            warnings->push_back(message);
    };
    const std::string_view text = withoutByteOrderMark(textIn);
    const std::vector<CsvLine> lines = meaningfulCsvLines(text, CsvComments::HashLines);
    if (lines.empty())
        throwInputError(source, "", "no header line: the file is empty or holds only comments");

    const std::vector<std::string> header = splitCsvCells(lines.front().text);
    const int headerNo = lines.front().number;
    ExperimentTable table;
    std::map<std::string, size_t> seen;
    const std::vector<ColumnRole> roles = readHeader(header, headerNo, source, table, seen, warn);

    int previousLine = 0;
    for (size_t r = 1; r < lines.size(); ++r) {
        const CsvLine& line = lines[r];
        const std::vector<std::string> cells = splitCsvCells(line.text);
        if (cells.size() < header.size() && tolerateTruncatedLastLine && r + 1 == lines.size() &&
            !line.endsWithNewline) {
            warn(formatInputError(source, "line " + std::to_string(line.number),
                                  "incomplete last row (the recording stopped while writing "
                                  "it), dropped"));
            break;
        }
        checkCellCount(cells, header, line.number, headerNo, source);
        double t = 0;
        robot::JointArray refs{};
        for (size_t c = 0; c < header.size(); ++c) {
            const ColumnRole& role = roles[c];
            if (role.role == Role::Ignored)
                continue;
            const double value = readCell(cells[c], role, line.number, header[c], source);
            if (role.role == Role::Time)
                t = value;
            else if (role.role == Role::Ref)
                refs[static_cast<size_t>(role.ref)] = value;
            else
                role.values->push_back(value);
        }
        if (!table.t_s.empty() && !(t > table.t_s.back()))
            throwInputError(source, csvPlace(line.number, "t"),
                            "t must be strictly increasing: line " + std::to_string(previousLine) +
                                " has t = " + detail::formatValue(table.t_s.back()),
                            shortenedCell(cells[seen.at("t")]));
        table.t_s.push_back(t);
        table.refs_deg.push_back(refs);
        previousLine = line.number;
    }
    warnAboutEmptyTable(table, headerNo, source, warn);
    return table;
}

} // namespace gs::ident
