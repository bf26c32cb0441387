add_library(gs_common STATIC
    error.cpp
    csv_lines.cpp
    atomic_file.cpp
    io_fault.cpp
    secret_file.cpp
    json_util.cpp
    rng.cpp
    resources.cpp
    task_pool.cpp
)
target_include_directories(gs_common PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(gs_common PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads)
target_compile_definitions(gs_common PUBLIC
    GS_RESOURCE_DIR_BUILD="${GS_RESOURCE_DIR_BUILD}"
    GS_RESOURCE_DIR_INSTALL="${GS_RESOURCE_DIR_INSTALL}")
set_target_properties(gs_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
