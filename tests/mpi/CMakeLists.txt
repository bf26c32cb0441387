# gaitstudio-cli --mpi under mpirun (label mpi); only when the CLI was built with MPI.
if(TARGET gs_mpi AND TARGET gaitstudio-cli)
    gs_add_test(test_mpi SOURCES test_mpi.cpp LIBS Qt6::Core LABELS mpi TIMEOUT 900 COST 100)
    target_compile_definitions(test_mpi PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
    add_dependencies(test_mpi gaitstudio-cli)
    if(TARGET gs_sim_mujoco) # ranks against threads with the MuJoCo engine
        gs_add_test_run(test_mpi_mujoco PROGRAM test_mpi LABELS mpi TIMEOUT 900
                        ENV GS_TEST_ENGINE=mujoco)
    endif()
endif()
