#include "ident/paper_search.h"

#include <algorithm>

namespace gs::ident {

namespace {

double narrowShare(const std::string& name) {
    return name == "k" || name == "omega_max" ? kPaperNarrowStrong : kPaperNarrowSlight;
}

void append(SearchResult& to, const SearchResult& run) {
    to.history.insert(to.history.end(), run.history.begin(), run.history.end());
    to.cancelled = to.cancelled || run.cancelled;
    if (to.best.empty() || run.bestError < to.bestError) {
        to.best = run.best;
        to.bestError = run.bestError;
    }
}

} // namespace

SearchResult paperSearch(Objective& f, const std::vector<double>& start, int maxEvaluations,
                         uint64_t seed, const ProgressCallback& progress) {
    SearchResult out;
    const int perRun = std::max(1, maxEvaluations / (kPaperRuns + 1));
    for (int k = 0; k < kPaperRuns && !out.cancelled; ++k)
        append(out, searchEA(f, start, perRun, kPaperPopulation, seed + static_cast<uint64_t>(k),
                             progress));
    if (out.cancelled)
        return out;
    // the narrowed box around the best of the three runs; the best carried across
    std::vector<double> value(f.dimension());
    for (size_t i = 0; i < f.dimension(); ++i) {
        value[i] = f.physical(i, out.best[i]);
        const Bounds b = f.bounds()[i];
        const double half = narrowShare(f.names()[i]) * (b.hi - b.lo);
        f.setBounds(i, {std::max(b.lo, value[i] - half), std::min(b.hi, value[i] + half)});
    }
    for (size_t i = 0; i < f.dimension(); ++i)
        out.best[i] = f.normalised(i, value[i]);
    const int rest = std::max(1, maxEvaluations - kPaperRuns * perRun);
    append(out, searchEA(f, out.best, rest, kPaperPopulation,
                         seed + static_cast<uint64_t>(kPaperRuns), progress));
    return out;
}

} // namespace gs::ident
