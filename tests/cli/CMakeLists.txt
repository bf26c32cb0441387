gs_add_test(test_cli SOURCES test_cli.cpp LIBS Qt6::Core TIMEOUT 600)
target_compile_definitions(test_cli PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
add_dependencies(test_cli gaitstudio-cli)

gs_add_test(test_cli_render SOURCES test_cli_render.cpp LIBS Qt6::Core gs_render TIMEOUT 300)
target_compile_definitions(test_cli_render PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
add_dependencies(test_cli_render gaitstudio-cli)
