# Walking a gait in the simulator and judging it: the bridge between gaits, the simulator and
# the evolutionary algorithm's fitness.
add_library(gs_evaluation STATIC
    gait_evaluator.cpp
    cross_engine.cpp
)
target_link_libraries(gs_evaluation PUBLIC gs_sim gs_gait)
set_target_properties(gs_evaluation PROPERTIES POSITION_INDEPENDENT_CODE ON)
