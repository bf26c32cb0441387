# Precompiled headers for the tests. A test is one source file, so the unity build (see the
# top-level CMakeLists.txt) cannot share its headers with anything; most of its compile time
# is nlohmann/json, Eigen and Qt parsed again. Each header set is compiled once, by a small
# anchor target, and every test of its kind reuses it (REUSE_FROM). Only headers that no
# project macro changes belong in these sets: <QTest> is left out because qtest.h reads
# QT_NETWORK_LIB, QT_GUI_LIB and QT_WIDGETS_LIB, which differ between the tests. A compiler
# that finds a precompiled header unusable falls back to the headers themselves
# (-Winvalid-pch names it), so a set never changes the code, only how fast it compiles.
option(GS_PCH "Precompile the headers the tests share (faster builds)" ON)

set(GS_PCH_CORE_HEADERS
    <algorithm> <array> <chrono> <cmath> <cstdint> <cstdio> <filesystem> <functional>
    <limits> <map> <memory> <optional> <set> <sstream> <stdexcept> <string> <vector>
    <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry>
    <QObject> <QString> <QStringList> <QDir> <QFile> <QFileInfo> <QTemporaryDir>
    <QElapsedTimer> <QTimer>)
set(GS_PCH_WIDGETS_HEADERS ${GS_PCH_CORE_HEADERS} <QtWidgets> <qcustomplot.h>)

# gs_pch_anchor(KIND LIBS...): the target that compiles KIND's header set (core or widgets)
# against LIBS, whose include paths and definitions the reusing tests see too.
function(gs_pch_anchor kind)
    if(NOT GS_PCH)
        return()
    endif()
    set(anchor gs_pch_${kind})
    add_library(${anchor} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_anchor.cpp)
    target_link_libraries(${anchor} PRIVATE ${ARGN})
    set_target_properties(${anchor} PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
    if(kind STREQUAL "core")
        target_precompile_headers(${anchor} PRIVATE ${GS_PCH_CORE_HEADERS})
    elseif(kind STREQUAL "widgets")
        target_precompile_headers(${anchor} PRIVATE ${GS_PCH_WIDGETS_HEADERS})
    else()
        message(FATAL_ERROR "gs_pch_anchor: unknown kind ${kind}")
    endif()
    gs_pch_compile_options(${anchor})
endfunction()

# g++ 12 loses the system-header status of precompiled headers for its middle-end warnings:
# -Warray-bounds and -Wstringop-overflow then report libstdc++'s own string code, inlined into
# ours (std::string + "..." is enough), which they never do without a precompiled header.
# Where a precompiled header is used they are off; every other build keeps them.
function(gs_pch_compile_options target)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
    endif()
endfunction()

# gs_use_pch(TARGET KIND): TARGET's sources start with KIND's precompiled headers.
function(gs_use_pch target kind)
    if(NOT GS_PCH)
        return()
    endif()
    # One -fPIC for all: a precompiled header is only reused under the flags it was made with.
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_precompile_headers(${target} REUSE_FROM gs_pch_${kind})
    gs_pch_compile_options(${target})
endfunction()
