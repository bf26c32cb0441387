# Fuzz targets beyond the link frame decoder (libFuzzer + ASan + UBSan, built by
# run_fuzz_target.sh with clang++ from the sources): the daemon's gait store (the upload state
# machine and the gait parser behind it) fed upload frame sequences. Seeds: corpus/NAME. Each
# runs GS_FUZZ_SECONDS (20 s) as fuzz_NAME (label "fuzz", in CI) and GS_FUZZ_LONG_SECONDS
# (300 s) as fuzz_NAME_long ("fuzz;long").
if(NOT DEFINED GS_FUZZ_SECONDS)
    set(GS_FUZZ_SECONDS 20)
endif()
if(NOT DEFINED GS_FUZZ_LONG_SECONDS)
    set(GS_FUZZ_LONG_SECONDS 300)
endif()
math(EXPR fuzz_long_timeout "${GS_FUZZ_LONG_SECONDS} + 600")
foreach(target gait_store)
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
        set(work "${CMAKE_CURRENT_BINARY_DIR}/${name}")
        file(MAKE_DIRECTORY "${work}")
        add_test(NAME ${name}
                 COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh" ${target} ${seconds}
                         "${work}")
        set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "${labels}"
                             TIMEOUT ${timeout})
    endforeach()
endforeach()
