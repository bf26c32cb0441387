#pragma once
// The paper's identification procedure (section 6.2) as a global search: its population-level
// EA (searchEA) with a maximal population of Mp = 100, three independent runs over the whole
// box, then the search space narrowed around the best of the three — strongly for the
// servo's k and ω_max, slightly for the masses and any effect's parameters — and a fourth run
// in it. The budget is split evenly over the four runs. `identify --method paper`.
#include "ident/optimizers.h"

namespace gs::ident {

inline constexpr int kPaperPopulation = 100; // Mp
inline constexpr int kPaperRuns = 3;
/// Half-widths of the narrowed box around the best, in shares of each parameter's range.
inline constexpr double kPaperNarrowStrong = 0.05; // k, omega_max
inline constexpr double kPaperNarrowSlight = 0.25; // the masses, effect parameters

/// Leaves `f` with the narrowed bounds; the result's best is in their normalisation and is
/// never worse than `start`.
SearchResult paperSearch(Objective& f, const std::vector<double>& start, int maxEvaluations,
                         uint64_t seed, const ProgressCallback& progress);

} // namespace gs::ident
