add_library(gs_gait STATIC
    rules.cpp
    gait.cpp
    genotype.cpp
    phenotype_key.cpp
    validation.cpp
    gait_file.cpp
)
target_include_directories(gs_gait PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(gs_gait PUBLIC gs_robot gs_common)
set_target_properties(gs_gait PROPERTIES POSITION_INDEPENDENT_CODE ON)
