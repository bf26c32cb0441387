#pragma once
// A run's history as CSV (gaitstudio-cli evolve --history H.csv): one row per HistoryPoint,
// header iteration,evaluations,best,mean,population,best_speed_mps. Written by the CLI, read
// back by gaitstudio-cli fig14 to summarise a campaign run one call per seed.
#include "evo/result.h"

#include <string>
#include <vector>

namespace gs::evo {

/// The CSV text (9 significant digits, '.' decimal point).
std::string historyCsv(const std::vector<HistoryPoint>& history);

/// Parses historyCsv's text. Throws gs::InputError naming `sourceName`, the line and column and
/// the offending cell for a wrong header, a row of the wrong length, a cell that is not a
/// number, a negative count, or iterations or evaluations that go down.
std::vector<HistoryPoint> readHistoryCsv(const std::string& text, const std::string& sourceName);

/// readHistoryCsv of a file (a file that cannot be read is an InputError naming it).
std::vector<HistoryPoint> loadHistoryCsv(const std::string& path);

} // namespace gs::evo
