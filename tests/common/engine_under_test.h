#pragma once
// The model of the engine-independent tests: the default robot on ODE, or on the engine that
// GS_TEST_ENGINE names. CMake runs such tests a second time with GS_TEST_ENGINE=mujoco when
// the MuJoCo engine is built (the *_mujoco runs), so they hold on both engines.
#include "sim/model.h"

#include <cstdlib>

namespace gs::test {

inline sim::SimModel modelUnderTest() {
    sim::SimModel m = sim::defaultModel();
    if (const char* e = std::getenv("GS_TEST_ENGINE"))
        m.engine = sim::parseEngine(e, "GS_TEST_ENGINE");
    return m;
}

} // namespace gs::test
