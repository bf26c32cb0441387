# Checking a gait in the simulator before anything moves the robot: joint ranges, joint speeds,
# static stability, torque, falls and collisions, as findings with severities (README.md).
add_library(gs_safety STATIC
    safety_report.cpp
    reference_checks.cpp
    support_polygon.cpp
    gait_safety.cpp
)
target_link_libraries(gs_safety PUBLIC gs_evaluation gs_common)
set_target_properties(gs_safety PROPERTIES POSITION_INDEPENDENT_CODE ON)
