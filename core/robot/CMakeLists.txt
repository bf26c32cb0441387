add_library(gs_robot STATIC
    robot.cpp
    robot_file.cpp
    kinematics.cpp
    leg_states.cpp
    convex_hull.cpp
)
target_link_libraries(gs_robot PUBLIC gs_common)
set_target_properties(gs_robot PROPERTIES POSITION_INDEPENDENT_CODE ON)
