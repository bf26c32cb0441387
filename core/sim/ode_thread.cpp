#include "sim/ode_thread.h"

#include <mutex>
#include <ode/ode.h>

namespace gs::sim {

void ensureOdeReadyForThisThread() {
    static std::once_flag once;
    std::call_once(once, [] { dInitODE2(0); });
    thread_local bool ready = false;
    if (!ready) {
        dAllocateODEDataForThread(dAllocateMaskAll);
        ready = true;
    }
}

} // namespace gs::sim
