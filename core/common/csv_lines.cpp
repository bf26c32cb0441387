#include "common/csv_lines.h"

#include "common/text.h"

namespace gs {

std::vector<CsvLine> meaningfulCsvLines(std::string_view text, CsvComments comments) {
    std::vector<CsvLine> lines;
    size_t pos = 0;
    int number = 0;
    while (pos < text.size()) {
        const size_t nl = text.find('\n', pos);
        CsvLine line;
        line.number = ++number;
        line.endsWithNewline = nl != std::string_view::npos;
        line.text = text.substr(pos, line.endsWithNewline ? nl - pos : std::string_view::npos);
        if (!line.text.empty() && line.text.back() == '\r')
            line.text.remove_suffix(1);
        pos = line.endsWithNewline ? nl + 1 : text.size();
        const std::string_view t = trimmed(line.text);
        if (t.empty() || (comments == CsvComments::HashLines && t.front() == '#'))
            continue;
        lines.push_back(line);
    }
    return lines;
}

std::vector<std::string> splitCsvCells(std::string_view line) {
    std::vector<std::string> cells;
    std::string cell;
    bool inQuotes = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (inQuotes) {
            if (ch != '"')
                cell += ch;
            else if (i + 1 < line.size() && line[i + 1] == '"')
                cell += line[++i];
            else
                inQuotes = false;
        } else if (ch == ',') {
            cells.emplace_back(trimmed(cell));
            cell.clear();
        } else if (ch == '"' && trimmed(cell).empty()) {
            inQuotes = true;
            cell.clear();
        } else {
            cell += ch;
        }
    }
    cells.emplace_back(trimmed(cell));
    return cells;
}

std::string csvPlace(int line, const std::string& column) {
    return "line " + std::to_string(line) + ", column " + column;
}

std::string shortenedCell(std::string_view cell) {
    if (cell.size() > 60)
        return std::string(cell.substr(0, 57)) + "...";
    return std::string(cell);
}

} // namespace gs
