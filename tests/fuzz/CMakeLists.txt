# libFuzzer targets beyond the link frame decoder (libFuzzer + ASan + UBSan), seeded from
# corpus/NAME (README.md):
#   gait_store        the daemon's upload state machine (and the gait parser behind it) fed
#                     UPLOAD_* frame sequences
#   gait_parser       the gait JSON parser alone, on texts up to the daemon's 256 KiB
#   robot_controller  the daemon's protocol logic (RobotController, its gait store and player,
#                     the login guard, the simulated robot) fed frame sequences on 3 links
#   dataset_csv       the experiment CSV reader
#   dataset_manifest  the dataset.json reader (with the CSVs it names) and the recorder's
#                     rewrite of it
# Each runs GS_FUZZ_SECONDS (20 s) as fuzz_NAME (label "fuzz", in CI) and GS_FUZZ_LONG_SECONDS
# (300 s) as fuzz_NAME_long ("fuzz;long"), keeping its corpus in the build tree.
#
# With GS_FUZZ (a clang tree with GS_SANITIZE, e.g. the CI's build/asan; top-level
# CMakeLists.txt) the targets are built here once and link the engine libraries, which get
# -fsanitize=fuzzer-no-link (coverage for libFuzzer; the sanitizer runtime serves the hooks
# in every other program of that tree). Otherwise run_fuzz_target.sh compiles each target
# with clang++ from the sources inside its test (skipped, 77, without clang or libFuzzer).
set(GS_FUZZ_SECONDS 20 CACHE STRING "Seconds each short fuzz test (label fuzz) fuzzes")
set(GS_FUZZ_LONG_SECONDS 300 CACHE STRING "Seconds each long fuzz test (fuzz;long) fuzzes")
math(EXPR fuzz_long_timeout "${GS_FUZZ_LONG_SECONDS} + 600")

# Largest input per target: the daemon takes gaits up to 256 KiB.
set(fuzz_targets gait_store gait_parser robot_controller dataset_csv dataset_manifest)
set(max_len_gait_store 65536)
set(max_len_gait_parser 262144)
set(max_len_robot_controller 16384)
set(max_len_dataset_csv 65536)
set(max_len_dataset_manifest 65536)
set(libs_gait_store gs_robotd_core)
set(libs_gait_parser gs_gait)
set(libs_robot_controller gs_robotd_core)
set(libs_dataset_csv gs_dataset)
set(libs_dataset_manifest gs_dataset)

if(GS_FUZZ)
    foreach(lib gs_common gs_robot gs_gait gs_link_protocol gs_dataset gs_robotd_core)
        target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
    foreach(target ${fuzz_targets})
        add_executable(fuzz_${target} fuzz_${target}.cpp)
        target_link_libraries(fuzz_${target} PRIVATE ${libs_${target}})
        set_target_properties(fuzz_${target} PROPERTIES AUTOMOC OFF)
        target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
        target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()

foreach(target ${fuzz_targets})
    foreach(kind short long)
        if(kind STREQUAL short)
            set(name fuzz_${target})
            set(seconds ${GS_FUZZ_SECONDS})
            set(labels fuzz)
            set(timeout 900)
        else()
            set(name fuzz_${target}_long)
            set(seconds ${GS_FUZZ_LONG_SECONDS})
            set(labels "fuzz;long")
            set(timeout ${fuzz_long_timeout})
        endif()
        set(work "${CMAKE_CURRENT_BINARY_DIR}/work/${name}")
        file(MAKE_DIRECTORY "${work}/corpus")
        if(GS_FUZZ)
            # New units go to the first folder; the committed seeds are only read.
            add_test(NAME ${name}
                     COMMAND fuzz_${target} -max_total_time=${seconds} -print_final_stats=1
                             -max_len=${max_len_${target}} -rss_limit_mb=2048 -timeout=10
                             -artifact_prefix=${work}/ "${work}/corpus"
                             "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}"
                     WORKING_DIRECTORY "${work}")
        else()
            add_test(NAME ${name}
                     COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh" ${target}
                             ${seconds} "${work}")
            set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
        endif()
        set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
    endforeach()
endforeach()
