#include "evo/history_csv.h"

#include "common/atomic_file.h"
#include "common/error.h"
#include "evo/csv_rows.h"

#include <sstream>

namespace gs::evo {

namespace {

const std::vector<std::string> kHeader = {"iteration", "evaluations", "best",
                                          "mean",      "population",  "best_speed_mps"};

int64_t count(const detail::CsvRow& row, size_t column, const std::string& source) {
    const int64_t v = detail::csvInteger(row, column, kHeader, source);
    if (v < 0)
        throwInputError(source, detail::csvWhere(row, kHeader[column]), "negative count",
                        row.cells[column]);
    return v;
}

} // namespace

std::string historyCsv(const std::vector<HistoryPoint>& history) {
    std::ostringstream s;
    s.precision(9);
    s << detail::joinedHeader(kHeader) << "\n";
    for (const auto& h : history)
        s << h.iteration << "," << h.evaluations << "," << h.bestFitness << "," << h.meanFitness
          << "," << h.populationSize << "," << h.bestSpeed_mps << "\n";
    return s.str();
}

std::vector<HistoryPoint> readHistoryCsv(const std::string& text, const std::string& sourceName) {
    std::vector<HistoryPoint> out;
    for (const detail::CsvRow& row :
         detail::readCsvRows(text, sourceName, kHeader, "a run's history (evolve --history)")) {
        HistoryPoint p;
        p.iteration = count(row, 0, sourceName);
        p.evaluations = count(row, 1, sourceName);
        p.bestFitness = detail::csvNumber(row, 2, kHeader, sourceName);
        p.meanFitness = detail::csvNumber(row, 3, kHeader, sourceName);
        const int64_t population = count(row, 4, sourceName);
        if (population > 1000000000)
            throwInputError(sourceName, detail::csvWhere(row, kHeader[4]), "population too large",
                            row.cells[4]);
        p.populationSize = static_cast<int>(population);
        p.bestSpeed_mps = detail::csvNumber(row, 5, kHeader, sourceName);
        if (!out.empty()) {
            const HistoryPoint& before = out.back();
            if (p.iteration < before.iteration)
                throwInputError(sourceName, detail::csvWhere(row, kHeader[0]),
                                "goes down (the row before has " +
                                    std::to_string(before.iteration) + ")",
                                row.cells[0]);
            if (p.evaluations < before.evaluations)
                throwInputError(sourceName, detail::csvWhere(row, kHeader[1]),
                                "goes down (the row before has " +
                                    std::to_string(before.evaluations) + ")",
                                row.cells[1]);
        }
        out.push_back(p);
    }
    return out;
}

std::vector<HistoryPoint> loadHistoryCsv(const std::string& path) {
    return readHistoryCsv(readWholeFile(path), path);
}

} // namespace gs::evo
