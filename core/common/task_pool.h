#pragma once
// One process-wide pool of persistent worker threads behind gs::parallelFor. Threads are
// started when a call first needs them and live until the process ends, so a worker's
// per-thread state (ODE's thread data, a simulator) is made once, not for every call.
//
// A call may come from inside a worker (a diagnosis fits candidates in parallel and each fit
// replays experiments in parallel): the caller always works on its own job, and idle workers
// join it, so nested calls never wait for a thread that is not coming.
#include <cstddef>
#include <functional>

namespace gs {

/// Runs fn(i, slot) for i in [0, n) on up to `threads` threads, the calling thread included.
/// `slot` is in [0, threads) and is never used by two threads of the same call at once, so
/// per-slot state needs no lock. The first exception thrown propagates when the call ends.
void runOnTaskPool(size_t n, int threads, const std::function<void(size_t, int)>& fn);

/// Worker threads the pool has started so far (tests).
int taskPoolThreadCount();

} // namespace gs
