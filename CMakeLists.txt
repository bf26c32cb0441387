cmake_minimum_required(VERSION 3.25)
project(GaitStudio VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Design, evolve, simulate and upload gaits for the hexapod Ragno")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# Release makes the code RelWithDebInfo makes (-O2), without the debug information (10 % of
# the build's CPU time here): both builds give bit-identical figures. Only CMake's own
# default is replaced; a -DCMAKE_CXX_FLAGS_RELEASE=... of the user's stays.
foreach(lang C CXX)
    if(CMAKE_${lang}_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
        set(CMAKE_${lang}_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)
    endif()
endforeach()

option(GS_BUILD_GUI "Build the Qt desktop studio and widgets" ON)
option(GS_BUILD_TESTS "Build the tests" ON)
option(GS_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GS_WERROR "Treat warnings as errors" OFF)
# Unity builds: each library and program compiles its sources in batches of 16, so the
# headers (nlohmann/json, Eigen, Qt) and their templates are compiled once per batch instead
# of once per file (with the tests' precompiled headers, a whole build takes 40 % less CPU
# time: docs/measurements/2026-12-25-build-and-ci-time.md). A change to one file recompiles
# its batch; the dev preset turns this off for quick rebuilds. Tests build file by file.
option(GS_UNITY_BUILD "Compile the sources of each target in batches (faster whole builds)" ON)
if(GS_UNITY_BUILD)
    set(CMAKE_UNITY_BUILD ON)
    set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()

add_compile_options(-Wall -Wextra)
if(GS_WERROR)
    add_compile_options(-Werror)
endif()
if(GS_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

# GS_FUZZ: the libFuzzer targets of tests/fuzz and tests/link are CMake targets, linked against
# the engine libraries they fuzz (instrumented for coverage there). Only in a clang tree with
# the sanitizers on (the CI's build/asan) and a clang with its libFuzzer runtime; elsewhere
# the fuzz tests compile themselves with clang++ (tests/fuzz/run_fuzz_target.sh).
set(GS_FUZZ OFF)
if(GS_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES Clang)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
    check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
]] GS_HAVE_LIBFUZZER)
    unset(CMAKE_REQUIRED_FLAGS)
    if(GS_HAVE_LIBFUZZER)
        set(GS_FUZZ ON)
    endif()
endif()

# Where the bundled robots, gaits and examples live in the build tree and after install.
set(GS_RESOURCE_DIR_BUILD "${CMAKE_CURRENT_SOURCE_DIR}/resources")
include(GNUInstallDirs)
set(GS_RESOURCE_DIR_INSTALL "${CMAKE_INSTALL_FULL_DATADIR}/gaitstudio")
set(GS_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Shared spec and data (tests only)")

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(GS_BUILD_TESTS)
    enable_testing()
    find_package(Qt6 REQUIRED COMPONENTS Test Core)
endif()

include(cmake/GsPrecompiledHeaders.cmake)
add_subdirectory(core)
add_subdirectory(app)
if(GS_BUILD_GUI)
    add_subdirectory(widgets)
endif()
if(GS_BUILD_TESTS)
    add_subdirectory(tests)
endif()
add_subdirectory(packaging)

