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
    thread_local bool ready = false;
    if (!ready) {
        dAllocateODEDataForThread(dAllocateMaskAll);
        ready = true;
    }
}

} // namespace gs::sim
