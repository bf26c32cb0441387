# Scale-out over MPI ranks (gs_mpi): the only engine target that links MPI; built only when an
# MPI implementation is found. The rest of core stays MPI-free.
find_package(MPI COMPONENTS C QUIET)
if(NOT MPI_C_FOUND)
    message(STATUS "MPI not found: gs_mpi (gaitstudio-cli --mpi) is not built")
    return()
endif()
add_library(gs_mpi STATIC
    session.cpp
    task_farm.cpp
    evo_backend.cpp
)
target_include_directories(gs_mpi PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(gs_mpi PUBLIC gs_evo gs_gait gs_common PRIVATE MPI::MPI_C)
# The C API from C++: keep mpi.h from pulling in the (deprecated) C++ bindings.
target_compile_definitions(gs_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)

# Diagnosis candidates over ranks, when the identification engine is built.
if(TARGET gs_ident)
    target_sources(gs_mpi PRIVATE ident_backend.cpp)
    target_link_libraries(gs_mpi PUBLIC gs_ident)
endif()
