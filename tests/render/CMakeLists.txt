gs_add_test(test_render SOURCES test_render.cpp test_scene.cpp LIBS gs_render)
# Failed golden comparisons write the actual image and a diff image here.
target_compile_definitions(test_render PRIVATE
    GS_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-output")
