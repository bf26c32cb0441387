# gaitstudio-cli --mpi under mpirun (label mpi); only when the CLI was built with MPI.
if(TARGET gs_mpi AND TARGET gaitstudio-cli)
    gs_add_test(test_mpi SOURCES test_mpi.cpp LIBS Qt6::Core LABELS mpi TIMEOUT 900 COST 100)
    target_compile_definitions(test_mpi PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
    add_dependencies(test_mpi gaitstudio-cli)
endif()
