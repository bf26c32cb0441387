foreach(t test_link_protocol test_link_malformed)
    gs_add_test(${t} SOURCES ${t}.cpp link_test_support.h LIBS gs_link_protocol)
endforeach()
# The daemon's protocol logic in-process (regressions found by tests/fuzz).
gs_add_test(test_robot_controller SOURCES test_robot_controller.cpp LIBS gs_robotd_core)

# Fuzzing the decoder (libFuzzer + ASan + UBSan). With GS_FUZZ (a clang tree with the
# sanitizers, see tests/fuzz/CMakeLists.txt) the target is built here against gs_link_protocol,
# which tests/fuzz instruments for coverage; otherwise (the usual g++ build) run_fuzz.sh
# compiles it with clang++ directly from the sources. CTest runs it for GS_FUZZ_SECONDS as
# `fuzz_link_decoder` (label "fuzz", in CI) and for GS_FUZZ_LONG_SECONDS as
# `fuzz_link_decoder_long` (labels "fuzz;long"); exclude both with `ctest -LE fuzz`.
set(GS_FUZZ_SECONDS 20 CACHE STRING "Seconds each short fuzz test (label fuzz) fuzzes")
set(GS_FUZZ_LONG_SECONDS 300 CACHE STRING "Seconds each long fuzz test (fuzz;long) fuzzes")
set(fuzz_dir "${CMAKE_CURRENT_BINARY_DIR}/fuzz")
if(GS_FUZZ)
    add_executable(fuzz_link_decoder fuzz_link_decoder.cpp)
    target_link_libraries(fuzz_link_decoder PRIVATE gs_link_protocol)
    set_target_properties(fuzz_link_decoder PROPERTIES AUTOMOC OFF)
    target_compile_options(fuzz_link_decoder PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_link_decoder PRIVATE -fsanitize=fuzzer)
endif()
# A fuzz run of SECONDS keeping its corpus in WORKDIR, killed after TIMEOUT s.
function(gs_add_fuzz_test name seconds workdir timeout labels)
    if(TARGET fuzz_link_decoder)
        file(MAKE_DIRECTORY "${workdir}/corpus")
        add_test(NAME ${name} COMMAND fuzz_link_decoder -max_total_time=${seconds}
                                      -print_final_stats=1 "${workdir}/corpus")
    else()
        add_test(NAME ${name}
                 COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" ${seconds} "${workdir}")
        set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
endfunction()
gs_add_fuzz_test(fuzz_link_decoder ${GS_FUZZ_SECONDS} "${fuzz_dir}" 300 fuzz)
math(EXPR fuzz_long_timeout "${GS_FUZZ_LONG_SECONDS} + 300")
gs_add_fuzz_test(fuzz_link_decoder_long ${GS_FUZZ_LONG_SECONDS} "${fuzz_dir}_long"
                 ${fuzz_long_timeout} "fuzz;long")

# `cmake --build . --target fuzz_link` fuzzes for GS_FUZZ_SECONDS in the terminal.
add_custom_target(fuzz_link
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh" ${GS_FUZZ_SECONDS} "${fuzz_dir}"
    USES_TERMINAL
    COMMENT "Fuzzing the link frame decoder for ${GS_FUZZ_SECONDS} s")

# --- transports, the virtual robot (gaitstudio-robotd) and the CLI robot commands ---------
# The tests start gaitstudio-robotd (and gaitstudio-cli) as child processes.
set(GS_LINK_TOOL_DEFS
    GS_ROBOTD_PATH="$<TARGET_FILE:gaitstudio-robotd>"
    GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
gs_add_test(test_robotd SOURCES test_robotd.cpp robotd_process.cpp
            LIBS gs_link_transport Qt6::Network TIMEOUT 120)
target_compile_definitions(test_robotd PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_robotd gaitstudio-robotd)
gs_add_test(test_link_faults SOURCES test_link_faults.cpp robotd_process.cpp fault_proxy.cpp
            LIBS gs_link_transport Qt6::Network TIMEOUT 180)
target_compile_definitions(test_link_faults PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_link_faults gaitstudio-robotd)
gs_add_test(test_link_transport
            SOURCES test_link_transport.cpp
                    ${PROJECT_SOURCE_DIR}/app/robotd/gait_store.cpp
                    ${PROJECT_SOURCE_DIR}/app/cli/robot_experiments.cpp
            LIBS gs_link_recording gs_link_transport gs_ident gs_gait gs_dataset gs_robot)
target_include_directories(test_link_transport PRIVATE ${PROJECT_SOURCE_DIR}/app/robotd
                           ${PROJECT_SOURCE_DIR}/app/cli)
gs_add_test(test_robot_record SOURCES test_robot_record.cpp robotd_process.cpp
            LIBS gs_link_transport gs_dataset Qt6::Network TIMEOUT 180
            ARGS linkDropKeepsRowsMarksIncomplete recordingMatchesItsEngine)
# Compares what the virtual robot records with the shared baseline example.
gs_add_test_run(test_robot_record_shared PROGRAM test_robot_record TIMEOUT 180 NEEDS_SHARED
                ARGS recordsExp1AndExp5)
# The virtual robot on MuJoCo (gaitstudio-robotd --engine mujoco). Not recordsExp1AndExp5:
# the shared example was made by an ODE simulator, and its exp5 walks 0.45 m there against
# 0.34 m on MuJoCo (the engine gap, docs/simulator.md).
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_robot_record_mujoco PROGRAM test_robot_record TIMEOUT 180
                    ENV GS_TEST_ENGINE=mujoco
                    ARGS linkDropKeepsRowsMarksIncomplete recordingMatchesItsEngine)
endif()
target_compile_definitions(test_robot_record PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_robot_record gaitstudio-robotd gaitstudio-cli)
gs_add_test(test_link_streaming_long SOURCES test_link_streaming_long.cpp robotd_process.cpp
            LIBS gs_link_transport Qt6::Network LABELS long TIMEOUT 200)
target_compile_definitions(test_link_streaming_long PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_link_streaming_long gaitstudio-robotd)
# Issue 5 end to end: a robot with a hidden effect, recorded through the link, diagnosed.
# Minutes of real-time recording and a full diagnosis: not under the sanitizers.
# CI diagnoses against the stand effects that, like a command delay, make the servos lag. The
# floor-only candidates are two thirds of a whole diagnosis's CPU, and the two that act on both
# setups (weak servo, joint friction) are fitted on the floor too; this test runs alone, so its
# minutes are CI's. Every candidate: test_robot_diagnose_all, label long.
gs_add_test(test_robot_diagnose SOURCES test_robot_diagnose.cpp robotd_process.cpp
            LIBS gs_link_transport gs_sim Qt6::Network LABELS nosan TIMEOUT 2400
            ENV GS_DIAGNOSE_CANDIDATES=latency,backlash,deadband,gear_compliance)
target_compile_definitions(test_robot_diagnose PRIVATE ${GS_LINK_TOOL_DEFS})
gs_add_test_run(test_robot_diagnose_all PROGRAM test_robot_diagnose LABELS long TIMEOUT 2400)
set_tests_properties(test_robot_diagnose_all PROPERTIES RUN_SERIAL ON)
# The virtual robot runs in real time and drops the time it falls behind the wall clock: with
# two whole diagnoses beside it on two cores the recording is no longer the hidden model's
# (seen: verdict none, no residual channel white). It runs alone.
set_tests_properties(test_robot_diagnose PROPERTIES RUN_SERIAL ON)
add_dependencies(test_robot_diagnose gaitstudio-robotd gaitstudio-cli)
# Recording onto a disk that fills up (injected write failures): STOP first, rows kept.
gs_add_test(test_record_full_disk SOURCES test_record_full_disk.cpp robotd_process.cpp
            LIBS gs_link_recording gs_link_transport gs_dataset Qt6::Network TIMEOUT 120)
target_compile_definitions(test_record_full_disk PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_record_full_disk gaitstudio-robotd)
# The daemon under a hostile network (loopback only): per-address lockout, token files,
# connection cap, HELLO timeout, ERROR rate limit, a client that does not read.
gs_add_test(test_robotd_hostile SOURCES test_robotd_hostile.cpp robotd_process.cpp
            LIBS gs_link_transport Qt6::Network TIMEOUT 180)
target_compile_definitions(test_robotd_hostile PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_robotd_hostile gaitstudio-robotd gaitstudio-cli)
# 10 minutes of the owner streaming through the fault proxy beside a flooding client.
gs_add_test(test_robotd_soak SOURCES test_robotd_soak.cpp robotd_process.cpp fault_proxy.cpp
            LIBS gs_link_transport Qt6::Network LABELS long TIMEOUT 900)
target_compile_definitions(test_robotd_soak PRIVATE ${GS_LINK_TOOL_DEFS})
add_dependencies(test_robotd_soak gaitstudio-robotd)
