# The daemon's protocol logic and simulated hardware, Qt-free (also what tests/fuzz fuzzes).
add_library(gs_robotd_core STATIC
    virtual_robot.cpp
    gait_store.cpp
    gait_player.cpp
    auth_guard.cpp
    robot_controller.cpp
)
target_include_directories(gs_robotd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# robot_controller uses link_stats and link_text, plain C++ parts of gs_link_transport.
target_link_libraries(gs_robotd_core PUBLIC gs_link_transport gs_sim gs_gait)

# gaitstudio-robotd: the virtual robot behind the link protocol (docs/robot-protocol.md).
add_executable(gaitstudio-robotd
    main.cpp
    robotd_options.cpp
    endpoints.cpp
    pty_port.cpp
    robot_server.cpp
)
target_link_libraries(gaitstudio-robotd PRIVATE gs_robotd_core CLI11::CLI11 Qt6::Core
                      Qt6::Network)
install(TARGETS gaitstudio-robotd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
