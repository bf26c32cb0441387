#pragma once
// Internal to gs_evo: reading the plain CSV files the CLI writes (a run's history, a campaign's
// summary). Every error names the file, the line (1-based, blank lines count), the column and
// the offending text.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gs::evo::detail {

struct CsvRow {
    int line = 0;                   // 1-based
    std::vector<std::string> cells; // common/csv_lines.h splitCsvCells
};

/// The non-blank lines of `text` ('\n' or "\r\n"; a UTF-8 byte order mark dropped), split into
/// cells. The first row must be `header` exactly; every other row has as many cells. Throws
/// gs::InputError naming `source` and the line otherwise (what the file holds is `what`, e.g.
/// "a run's history").
std::vector<CsvRow> readCsvRows(std::string_view text, const std::string& source,
                                const std::vector<std::string>& header, const std::string& what);

/// "line 3, column best".
std::string csvWhere(const CsvRow& row, const std::string& column);

/// A whole number, or throws naming the cell.
int64_t csvInteger(const CsvRow& row, size_t column, const std::vector<std::string>& header,
                   const std::string& source);
/// A number as an ostream writes it ('.' decimal point, an exponent; "nan", "inf", "-inf" too).
double csvNumber(const CsvRow& row, size_t column, const std::vector<std::string>& header,
                 const std::string& source);

/// "a,b,c" of the names.
std::string joinedHeader(const std::vector<std::string>& header);

} // namespace gs::evo::detail
