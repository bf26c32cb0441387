#pragma once
// ODE's per-process and per-thread set-up (see shared platform notes): dInitODE2 once, and
// dAllocateODEDataForThread in every thread that simulates. Call before touching ODE.
//
// ODE's error and debug handlers (dError, dDebug: its argument and internal checks) abort the
// process by default, which would end a whole evolution, diagnosis or the robot daemon for one
// bad parameter set. Two layers keep a fatal ODE error to one evaluation:
// 1. Inputs that make ODE fail its checks (non-finite or non-positive masses and sizes, a
//    non-finite step or solver setting) are refused before ODE is called (Simulator's build
//    throws gs::InputError / sim::OdeError naming the value).
// 2. The handlers record the message and throw sim::OdeError. ODE 0.16 is C++ built with
//    unwind tables, so the exception unwinds through its frames; its checks (dUASSERT,
//    dIASSERT, dAASSERT) in the set-up calls sit before the state they guard is changed. An
//    error inside a step (seen: an internal assertion of the stepper on a diverging world)
//    may leave that world half updated, so the Simulator that met the error marks itself
//    failed (blewUp(), odeError()), is never stepped again, and does not tear its world down
//    (destroying it ran into ODE's checks again, in a destructor: a few kilobytes are left
//    allocated per such failure); the thread's ODE data is re-allocated before the next
//    simulator uses it. Callers see a failed replay or an unfit individual, never an abort.
#include <stdexcept>
#include <string>

namespace gs::sim {

void ensureOdeReadyForThisThread();

/// A fatal ODE error (dError or dDebug) in this thread, with ODE's message.
class OdeError : public std::runtime_error {
public:
    explicit OdeError(const std::string& message) : std::runtime_error(message) {}
};

/// After an OdeError: frees and re-allocates this thread's ODE data (collider caches), which
/// the interrupted call may have left inconsistent.
void resetOdeThreadData();

} // namespace gs::sim
