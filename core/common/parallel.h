#pragma once
// Runs fn(i, worker) for i in [0, n) on `threads` workers of the process-wide task pool
// (common/task_pool.h). Results are written by index, so the outcome does not depend on the
// number of threads; `worker` < threads is never shared by two threads at once, so per-worker
// state (a simulator, a replay session) needs no lock. The first exception thrown propagates.
#include "common/task_pool.h"

#include <algorithm>
#include <functional>
#include <thread>

namespace gs {

inline int defaultThreadCount() {
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

inline void parallelFor(size_t n, int threads, const std::function<void(size_t, int)>& fn) {
    runOnTaskPool(n, threads, fn);
}

} // namespace gs
