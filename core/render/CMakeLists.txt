# gs_render: the scene renderer over GL resolved through a proc-address callback, OSMesa and
# EGL (surfaceless) headless contexts, PNG files. No Qt here.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_library(gs_render STATIC
    scene.cpp
    geometry.cpp
    gl_functions.cpp
    gl_program.cpp
    shaders.cpp
    renderer.cpp
    render_passes.cpp
    headless.cpp
    headless_osmesa.cpp
    headless_egl.cpp
    png.cpp
    pendulum_scene.cpp
)
target_include_directories(gs_render PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(gs_render
    PUBLIC gs_common Eigen3::Eigen
    PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::LIBPNG)
set_target_properties(gs_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

# gs_robot_scene: the robot as a Scene — a simulated walk sampled for playback, a frame or a
# measured pose turned into boxes, camera presets, frame benchmarks. Shared by gaitstudio-cli
# render and the studio's 3D views; the renderer itself stays free of the simulator.
add_library(gs_robot_scene STATIC
    robot_recording.cpp
    robot_scene.cpp
    camera_presets.cpp
    pose_recording.cpp
    frame_bench.cpp
)
target_link_libraries(gs_robot_scene PUBLIC gs_render gs_evaluation gs_sim gs_robot)
set_target_properties(gs_robot_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)
