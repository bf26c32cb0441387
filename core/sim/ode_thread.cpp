#include "sim/ode_thread.h"

#include <cstdarg>
#include <mutex>
#include <ode/ode.h>

namespace gs::sim {

namespace {
// ODE prints non-fatal solver notes ("LCP internal error, s <= 0") to stderr when a fit
// tries a stiff corner of a parameter range; the step still completes and a run that really
// blows up is caught by Simulator::blewUp(). Keep them out of the user's terminal.
void quietOdeMessage(int, const char*, va_list) {}
} // namespace

void ensureOdeReadyForThisThread() {
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dSetMessageHandler(quietOdeMessage);
    });
    // Freed when the thread ends (worker threads of a QThreadPool or of an evolution come and
    // go; the task pool's live as long as the process).
    struct ThreadData {
        ThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
        ~ThreadData() { dCleanupODEAllDataForThread(); }
    };
    thread_local ThreadData data;
    (void)data;
}

} // namespace gs::sim
