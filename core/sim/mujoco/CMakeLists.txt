add_library(gs_mujoco_lib SHARED IMPORTED)
set_target_properties(gs_mujoco_lib PROPERTIES IMPORTED_LOCATION ${GS_MUJOCO_LIBRARY}
                                               INTERFACE_INCLUDE_DIRECTORIES ${GS_MUJOCO_INCLUDE_DIR})
add_library(gs_sim_mujoco STATIC
    mujoco_effects.cpp
    mujoco_engine.cpp
    mujoco_model.cpp
    mujoco_xml.cpp
)
# The engine uses gs_sim's model and effect registry, and gs_sim's factory makes this engine:
# a cycle of two static libraries, which CMake links twice over.
target_link_libraries(gs_sim_mujoco PUBLIC gs_sim gs_robot gs_mujoco_lib PkgConfig::ODE)
target_compile_definitions(gs_sim_mujoco PUBLIC GS_HAVE_MUJOCO)
set_target_properties(gs_sim_mujoco PROPERTIES POSITION_INDEPENDENT_CODE ON)
