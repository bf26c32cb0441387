# gaitstudio-robotd: the virtual robot behind the link protocol (docs/robot-protocol.md).
add_executable(gaitstudio-robotd
    main.cpp
    robotd_options.cpp
    virtual_robot.cpp
    gait_store.cpp
    gait_player.cpp
    auth_guard.cpp
    robot_controller.cpp
    endpoints.cpp
    pty_port.cpp
    robot_server.cpp
)
target_link_libraries(gaitstudio-robotd PRIVATE gs_link_transport gs_sim gs_gait CLI11::CLI11
                      Qt6::Core Qt6::Network)
install(TARGETS gaitstudio-robotd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
