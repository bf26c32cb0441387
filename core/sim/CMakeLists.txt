# The effect library: one file pair per effect (registry.cpp lists them), so that adding an
# effect touches no build file.
file(GLOB effect_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
add_library(gs_sim STATIC
    model.cpp
    model_servo.cpp
    parameters.cpp
    ode_thread.cpp
    engine.cpp
    simulator.cpp
    simulator_build.cpp
    simulator_contacts.cpp
    simulator_servos.cpp
    simulator_state.cpp
    recorder.cpp
    run.cpp
    servo/dc_motor.cpp
    servo/friction.cpp
    servo/joint_servo.cpp
    bench_effects.cpp
    bench_model.cpp
    bench_simulator.cpp
    ${effect_sources}
)
target_link_libraries(gs_sim PUBLIC gs_robot PkgConfig::ODE Threads::Threads)
set_target_properties(gs_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The MuJoCo engine (sim/mujoco/), when MuJoCo is found: Debian's libmujoco-dev. Its CMake
# package names a missing include folder (libqhull_r), so the library and header are found
# directly. Without it the studio builds with ODE alone and `--engine mujoco` says so.
option(GS_WITH_MUJOCO "Build the MuJoCo engine when MuJoCo is found" ON)
if(GS_WITH_MUJOCO)
    find_library(GS_MUJOCO_LIBRARY NAMES mujoco)
    find_path(GS_MUJOCO_INCLUDE_DIR NAMES mujoco/mujoco.h)
endif()
if(GS_WITH_MUJOCO AND GS_MUJOCO_LIBRARY AND GS_MUJOCO_INCLUDE_DIR)
    message(STATUS "MuJoCo engine: ${GS_MUJOCO_LIBRARY}")
    add_subdirectory(mujoco)
    target_link_libraries(gs_sim PUBLIC gs_sim_mujoco)
    target_compile_definitions(gs_sim PUBLIC GS_HAVE_MUJOCO)
else()
    message(STATUS "MuJoCo engine: not built (MuJoCo not found or GS_WITH_MUJOCO=OFF)")
endif()
