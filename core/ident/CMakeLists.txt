# --- measurement data sets: read, write, record (gs_dataset; depends on gs_common only) ---
add_library(gs_dataset STATIC
    dataset.cpp
    dataset_text.cpp
    dataset_csv_reader.cpp
    dataset_reader.cpp
    dataset_json.cpp
    dataset_writer.cpp
    dataset_recorder.cpp
    bench_log.cpp
)
target_link_libraries(gs_dataset PUBLIC gs_common)
set_target_properties(gs_dataset PROPERTIES POSITION_INDEPENDENT_CODE ON)
# --- end gs_dataset ---

# --- replay, scoring, comparison, identification, diagnosis (gs_ident) ---
add_library(gs_ident STATIC
    replay.cpp
    score.cpp
    compare.cpp
    standard_experiments.cpp
    synthesize.cpp
    noise_levels.cpp
    objective.cpp
    optimizers.cpp
    search_scale.cpp
    identify.cpp
    table1.cpp
    interval_check.cpp
    profile_check.cpp
    residual_stats.cpp
    paper_search.cpp
    diagnose.cpp
    diagnose_fit.cpp
    bench_compare.cpp
    diagnose_candidate.cpp
    diagnose_explain.cpp
    diagnose_loop.cpp
    bench_identify.cpp
    bench_diagnose.cpp
    bench_diagnose_terms.cpp
)
find_package(Ceres REQUIRED)
find_package(Pagmo REQUIRED)
target_link_libraries(gs_ident PUBLIC gs_dataset gs_sim PRIVATE Ceres::ceres Pagmo::pagmo)
set_target_properties(gs_ident PROPERTIES POSITION_INDEPENDENT_CODE ON)
