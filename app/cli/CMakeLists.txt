add_executable(gaitstudio-cli
    main.cpp
    cli_output.cpp
    cmd_simulate.cpp
    cmd_bench.cpp
    bench_reference.cpp
)
target_link_libraries(gaitstudio-cli PRIVATE gs_evaluation CLI11::CLI11 Threads::Threads)
install(TARGETS gaitstudio-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
