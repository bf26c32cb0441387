#pragma once
// Lines and cells of a CSV text, as every CSV reader of the engine splits them (core/ident's
// experiment tables, core/evo's campaign files): numbered as an editor numbers them, so that an
// error can name the line a person opens.
#include <string>
#include <string_view>
#include <vector>

namespace gs {

struct CsvLine {
    std::string_view text; // without the line break (and a '\r' before it)
    int number = 0;        // 1-based, counting every physical line
    bool endsWithNewline = false;
};

enum class CsvComments {
    None,      // every non-blank line is a row
    HashLines, // a line whose first non-blank character is '#' is a comment
};

/// The lines of `text` ('\n' or "\r\n") that carry a header or a row: blank lines (and comments,
/// where the format has them) dropped, each with its physical line number. A UTF-8 byte order
/// mark is the caller's to drop.
std::vector<CsvLine> meaningfulCsvLines(std::string_view text, CsvComments comments);

/// Splits at commas. A cell may be double-quoted (a spreadsheet's habit): commas inside the
/// quotes belong to the cell, "" stands for one quote, the quotes are removed. Cells are
/// trimmed of spaces and tabs.
std::vector<std::string> splitCsvCells(std::string_view line);

/// "line N, column C": where an error message points in a CSV file (`column` is the column's
/// name from the header, or its 1-based number where the header has none).
std::string csvPlace(int line, const std::string& column);

/// A cell as an error message quotes it: cut to 60 characters.
std::string shortenedCell(std::string_view cell);

} // namespace gs
