add_executable(gaitstudio-cli
    main.cpp
    cli_output.cpp
    cmd_simulate.cpp
    cmd_bench.cpp
    bench_reference.cpp
    cmd_evolve.cpp
    cmd_ident.cpp
)
target_link_libraries(gaitstudio-cli PRIVATE gs_evaluation gs_evo gs_ident CLI11::CLI11 Threads::Threads)
target_compile_definitions(gaitstudio-cli PRIVATE GS_CLI_HAS_EVOLVE GS_CLI_HAS_IDENT)
install(TARGETS gaitstudio-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# gaitstudio-cli robot ...: the robot link (core/link/transport) and live recording of data sets.
target_sources(gaitstudio-cli PRIVATE cmd_robot.cpp robot_session.cpp robot_experiments.cpp
               robot_rows.cpp robot_recording.cpp)
target_link_libraries(gaitstudio-cli PRIVATE gs_link_transport gs_dataset gs_gait Qt6::Core)
target_compile_definitions(gaitstudio-cli PRIVATE GS_CLI_HAS_ROBOT)
