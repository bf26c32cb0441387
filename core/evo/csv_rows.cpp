#include "evo/csv_rows.h"

#include "common/csv_lines.h"
#include "common/error.h"
#include "common/text.h"

#include <charconv>
#include <system_error>

namespace gs::evo::detail {

std::string joinedHeader(const std::vector<std::string>& header) {
    std::string out;
    for (const std::string& name : header)
        out += (out.empty() ? "" : ",") + name;
    return out;
}

std::string csvWhere(const CsvRow& row, const std::string& column) {
    return csvPlace(row.line, column);
}

std::vector<CsvRow> readCsvRows(std::string_view text, const std::string& source,
                                const std::vector<std::string>& header, const std::string& what) {
    text = withoutByteOrderMark(text);
    std::vector<CsvRow> rows;
    for (const CsvLine& line : meaningfulCsvLines(text, CsvComments::None))
        rows.push_back({line.number, splitCsvCells(line.text)});
    if (rows.empty())
        throwInputError(source, "",
                        "empty file: expected " + what + " with the header " +
                            joinedHeader(header));
    if (rows.front().cells != header)
        throwInputError(source, "line " + std::to_string(rows.front().line),
                        "not " + what + ": the header must be " + joinedHeader(header),
                        shortenedCell(joinedHeader(rows.front().cells)));
    for (size_t r = 1; r < rows.size(); ++r) {
        const CsvRow& row = rows[r];
        if (row.cells.size() != header.size())
            throwInputError(source, "line " + std::to_string(row.line),
                            std::to_string(row.cells.size()) + " cells where the header has " +
                                std::to_string(header.size()) +
                                (row.cells.size() > header.size()
                                     ? " (a decimal comma? '.' is the decimal point)"
                                     : ""),
                            shortenedCell(joinedHeader(row.cells)));
    }
    rows.erase(rows.begin());
    return rows;
}

namespace {

// The whole cell as a T (std::from_chars: no locale, no leading '+'), or throws `what`.
template <typename T>
T parsed(const CsvRow& row, size_t column, const std::vector<std::string>& header,
         const std::string& source, const char* what) {
    const std::string& cell = row.cells[column];
    T value{};
    const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size())
        throwInputError(source, csvWhere(row, header[column]), what, shortenedCell(cell));
    return value;
}

} // namespace

int64_t csvInteger(const CsvRow& row, size_t column, const std::vector<std::string>& header,
                   const std::string& source) {
    return parsed<int64_t>(row, column, header, source, "not a whole number");
}

double csvNumber(const CsvRow& row, size_t column, const std::vector<std::string>& header,
                 const std::string& source) {
    return parsed<double>(row, column, header, source, "not a number ('.' is the decimal point)");
}

} // namespace gs::evo::detail
