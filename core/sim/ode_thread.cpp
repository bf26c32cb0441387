#include "sim/ode_thread.h"

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <ode/ode.h>

namespace gs::sim {

namespace {
// ODE prints non-fatal solver notes ("LCP internal error, s <= 0") to stderr when a fit
// tries a stiff corner of a parameter range; the step still completes and a run that really
// blows up is caught by Simulator::blewUp(). Keep them out of the user's terminal.
void quietOdeMessage(int, const char*, va_list) {}

[[noreturn]] void raise(const char* kind, int num, const char* msg, va_list ap) {
    char text[512];
    std::vsnprintf(text, sizeof text, msg ? msg : "", ap);
    throw OdeError(std::string("ODE ") + kind + " " + std::to_string(num) + ": " + text);
}

// dError / dDebug call these and abort when they return: they never return (see the header).
void odeErrorHandler(int num, const char* msg, va_list ap) {
    raise("error", num, msg, ap);
}
void odeDebugHandler(int num, const char* msg, va_list ap) {
    raise("internal error", num, msg, ap);
}

// This thread's ODE data: allocated on first use, freed when the thread ends (worker threads
// of a QThreadPool or of an evolution come and go; the task pool's live as long as the
// process).
struct ThreadData {
    bool ready = false;
    void allocate() {
        if (!ready)
            dAllocateODEDataForThread(dAllocateMaskAll);
        ready = true;
    }
    void free() {
        if (ready)
            dCleanupODEAllDataForThread();
        ready = false;
    }
    ~ThreadData() { free(); }
};

ThreadData& threadData() {
    thread_local ThreadData data;
    return data;
}
} // namespace

void ensureOdeReadyForThisThread() {
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dSetMessageHandler(quietOdeMessage);
        dSetErrorHandler(odeErrorHandler);
        dSetDebugHandler(odeDebugHandler);
    });
    threadData().allocate();
}

void resetOdeThreadData() {
    if (!threadData().ready)
        return;
    threadData().free();
    ensureOdeReadyForThisThread();
}

} // namespace gs::sim
