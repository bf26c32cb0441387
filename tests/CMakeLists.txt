set(CMAKE_AUTOMOC ON)
# A test is one source with its moc and perhaps a helper: nothing to batch, and in a batch
# g++ would judge its lambdas as if they were in a header (-Wsubobject-linkage).
set(CMAKE_UNITY_BUILD OFF)
# Instead they share precompiled headers (cmake/GsPrecompiledHeaders.cmake): the widget tests
# one set, every other test another.
gs_pch_anchor(core gs_common Qt6::Core)
if(TARGET gs_widgets)
    gs_pch_anchor(widgets gs_widgets)
endif()

# The shared spec and example data (../shared) exist beside a developer's checkout and in CI,
# not in a user's clone. Data the product ships is tested from resources/ (GS_EXAMPLES_DIR);
# a run marked NEEDS_SHARED reads ../shared alone and is registered only where it exists.
if(EXISTS "${GS_SHARED_DIR}/data/baseline-example/dataset.json")
    set(GS_HAVE_SHARED ON)
else()
    set(GS_HAVE_SHARED OFF)
endif()
set_property(GLOBAL PROPERTY GS_TESTS_LEFT_OUT "")

# gs_add_test_run(NAME PROGRAM prog [ARGS a ...] [LABELS l ...] [TIMEOUT s] [ENV K=V ...]
#                 [NEEDS_SHARED])
# A CTest run of a test program (a second run of one gs_add_test built, with other functions
# or environment). ARGS: the test functions to run (QtTest), default all. ENV comes after the
# defaults, so it overrides them. NEEDS_SHARED: left out where ../shared does not exist.
function(gs_add_test_run name)
    cmake_parse_arguments(T "NEEDS_SHARED" "PROGRAM;TIMEOUT;COST" "ARGS;LABELS;ENV" ${ARGN})
    if(T_NEEDS_SHARED AND NOT GS_HAVE_SHARED)
        set_property(GLOBAL APPEND PROPERTY GS_TESTS_LEFT_OUT ${name})
        return()
    endif()
    add_test(NAME ${name} COMMAND ${T_PROGRAM} ${T_ARGS})
    # QTEST_FUNCTION_TIMEOUT: the identification tests run whole fits in one test function.
    set(env "QT_QPA_PLATFORM=offscreen" "GAITSTUDIO_RESOURCES=${PROJECT_SOURCE_DIR}/resources"
        "QTEST_FUNCTION_TIMEOUT=1800000" ${T_ENV})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}")
    if(T_LABELS)
        set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
    endif()
    if(T_TIMEOUT)
        set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
    endif()
    # COST: its seconds on an idle 2-core machine. A clean clone has no timing history, and
    # ctest -j2 then starts the tests in the order they are declared: the minutes-long
    # diagnoses would start late and end alone. With COST they start first.
    if(T_COST)
        set_tests_properties(${name} PROPERTIES COST ${T_COST})
    endif()
endfunction()

# gs_add_test(NAME SOURCES a.cpp ... LIBS lib ... [LABELS l ...] [TIMEOUT s] [ENV K=V ...]
#             [ARGS a ...] [NEEDS_SHARED]): builds test program NAME and runs it as test NAME.
function(gs_add_test name)
    cmake_parse_arguments(T "NEEDS_SHARED" "TIMEOUT;COST" "SOURCES;LIBS;LABELS;ENV;ARGS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    # The sanitizer run leaves these labels out (too slow, or MPI's own leaks): not built there.
    if(GS_SANITIZE AND T_LABELS MATCHES "nosan|long|mpi")
        set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
    target_link_libraries(${name} PRIVATE Qt6::Test ${T_LIBS})
    if(T_LIBS MATCHES "gs_widgets|gaitstudio_app")
        gs_use_pch(${name} widgets)
    elseif(T_LIBS MATCHES "gs_") # the engine's headers are on its include path
        gs_use_pch(${name} core)
    endif()
    target_compile_definitions(${name} PRIVATE
        GS_SHARED_DIR="${GS_SHARED_DIR}"
        GS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples"
        GS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set(shared "")
    if(T_NEEDS_SHARED)
        set(shared NEEDS_SHARED)
    endif()
    gs_add_test_run(${name} PROGRAM ${name} ARGS ${T_ARGS} LABELS ${T_LABELS}
                    TIMEOUT ${T_TIMEOUT} COST ${T_COST} ENV ${T_ENV} ${shared})
endfunction()

file(GLOB area_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${area_dirs})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${area} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
        add_subdirectory(${area})
    endif()
endforeach()

get_property(left_out GLOBAL PROPERTY GS_TESTS_LEFT_OUT)
list(LENGTH left_out left_out_count)
if(left_out_count GREATER 0)
    list(JOIN left_out ", " left_out_names)
    message(STATUS "Tests: ${left_out_count} left out because they read ${GS_SHARED_DIR}, "
                   "which does not exist here (the shared spec and example data): ${left_out_names}")
else()
    message(STATUS "Tests: all registered (shared data found at ${GS_SHARED_DIR})")
endif()
