#pragma once
// The one progress-and-cancel type of the engine's long calls (docs/ARCHITECTURE.md): a long
// call reports a Progress value now and then; the callback's false return cancels the call,
// which then returns what it has with its result's `cancelled` (or stop reason) set.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace gs {

struct Progress {
    std::string stage;   // what runs now, for a person ("evolve", "fitting 9 candidates", ...)
    double fraction = 0; // of the whole call, 0..1 (an estimate where the end is not known)
    int64_t done = 0;    // units done: evaluations, experiments, simulation steps, frames
    int64_t total = 0;   // units expected in all; 0: not known (no budget)
    /// The best value found so far where the call searches (the evolution's best fitness, an
    /// identification's best error); NaN otherwise.
    double best = std::numeric_limits<double>::quiet_NaN();
};

/// Called by a long engine call; returning false cancels it.
using ProgressCallback = std::function<bool(const Progress&)>;

/// `callback(p)`, or true (go on) without a callback.
inline bool reportProgress(const ProgressCallback& callback, const Progress& p) {
    return !callback || callback(p);
}

/// done/total clamped to 0..1 (0 when total is not positive).
inline double fractionOf(int64_t done, int64_t total) {
    if (total <= 0)
        return 0;
    const double f = static_cast<double>(done) / static_cast<double>(total);
    return f < 0 ? 0 : (f > 1 ? 1 : f);
}

} // namespace gs
