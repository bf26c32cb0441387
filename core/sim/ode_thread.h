#pragma once
// ODE's per-process and per-thread set-up (see shared platform notes): dInitODE2 once, and
// dAllocateODEDataForThread in every thread that simulates. Call before touching ODE.
namespace gs::sim {
void ensureOdeReadyForThisThread();
}
