add_library(gs_sim STATIC
    model.cpp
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
    bench_model.cpp
    bench_simulator.cpp
)
target_link_libraries(gs_sim PUBLIC gs_robot PkgConfig::ODE Threads::Threads)
set_target_properties(gs_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
