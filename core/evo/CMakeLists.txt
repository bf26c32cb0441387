add_library(gs_evo STATIC
    config.cpp
    stages.cpp
    result.cpp
    operators.cpp
    worker_pool.cpp
    cache.cpp
    evolution.cpp
    evo_json.cpp
    checkpoint.cpp
    seed_stats.cpp
    csv_rows.cpp
    history_csv.cpp
    campaign_summary.cpp
    campaign_reading.cpp
)
target_include_directories(gs_evo PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(gs_evo PUBLIC gs_gait gs_common Threads::Threads)
set_target_properties(gs_evo PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The simulator-based fitness: a gait walked by core/evaluation, and staged runs.
target_sources(gs_evo PRIVATE sim_fitness.cpp stage_run.cpp)
target_link_libraries(gs_evo PUBLIC gs_sim gs_evaluation)
