# The effect library: one file pair per effect (registry.cpp lists them), so that adding an
# effect touches no build file.
file(GLOB effect_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
add_library(gs_sim STATIC
    model.cpp
    model_servo.cpp
    parameters.cpp
    ode_thread.cpp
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
