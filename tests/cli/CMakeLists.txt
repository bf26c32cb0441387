gs_add_test(test_cli SOURCES test_cli.cpp LIBS Qt6::Core TIMEOUT 600)
target_compile_definitions(test_cli PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
add_dependencies(test_cli gaitstudio-cli)

# The render subcommand runs Mesa's llvmpipe, whose JIT memory LeakSanitizer cannot attribute
# (see tests/render/CMakeLists.txt): the CLI it starts keeps ASan's other checks only.
set(cli_render_env)
if(GS_SANITIZE)
    set(cli_render_env ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
gs_add_test(test_cli_render SOURCES test_cli_render.cpp LIBS Qt6::Core gs_render TIMEOUT 300
            ${cli_render_env})
target_compile_definitions(test_cli_render PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
add_dependencies(test_cli_render gaitstudio-cli)

gs_add_test(test_cli_bench SOURCES test_cli_bench.cpp LIBS Qt6::Core TIMEOUT 300)
target_compile_definitions(test_cli_bench PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
add_dependencies(test_cli_bench gaitstudio-cli)
