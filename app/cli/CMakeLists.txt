add_executable(gaitstudio-cli
    main.cpp
    cli_output.cpp
    engine_option.cpp
    cmd_simulate.cpp
    cmd_bench.cpp
    bench_reference.cpp
    cmd_evolve.cpp
    cmd_ident.cpp
    cmd_bench_diagnose.cpp
    cmd_import_bench.cpp
    cmd_check_gait.cpp
    completion.cpp
    # robot ...: the robot link (core/link/transport) and live recording of data sets
    cmd_robot.cpp
    robot_session.cpp
    robot_experiments.cpp
    robot_recording.cpp
    # render ...: headless pictures and the renderer benchmark (core/render)
    cmd_render.cpp
    # evolve --seeds/--stages/--summary: several runs in one call; fig14: their summary from
    # the history files of runs made one call each
    evolve_runs.cpp
    cmd_fig14.cpp
)
target_link_libraries(gaitstudio-cli PRIVATE gs_evaluation gs_evo gs_ident gs_safety CLI11::CLI11
                      Threads::Threads gs_link_recording gs_link_transport gs_dataset gs_gait
                      Qt6::Core gs_robot_scene gs_render)
install(TARGETS gaitstudio-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# gaitstudio-cli evolve|diagnose --mpi: MPI ranks (core/mpi), when MPI was found.
# bench: the plain MuJoCo loop, when the MuJoCo engine is built.
if(TARGET gs_sim_mujoco)
    target_sources(gaitstudio-cli PRIVATE bench_reference_mujoco.cpp)
endif()

if(TARGET gs_mpi)
    target_link_libraries(gaitstudio-cli PRIVATE gs_mpi)
    target_compile_definitions(gaitstudio-cli PRIVATE GS_CLI_HAS_MPI)
endif()
