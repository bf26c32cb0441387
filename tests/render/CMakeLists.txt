# Mesa's llvmpipe keeps the memory of its JIT-compiled shaders until process exit; LeakSanitizer
# reports it with frames inside the JIT code, where no suppression pattern can match them. The
# render test keeps ASan's other checks but not the leak report.
set(render_env)
if(GS_SANITIZE)
    set(render_env ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
gs_add_test(test_render SOURCES test_render.cpp test_scene.cpp LIBS gs_render ${render_env})
# Failed golden comparisons write the actual image and a diff image here.
target_compile_definitions(test_render PRIVATE
    GS_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-output")
gs_add_test(test_pendulum_scene SOURCES test_pendulum_scene.cpp LIBS gs_render ${render_env})
target_compile_definitions(test_pendulum_scene PRIVATE
    GS_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-output")
