gs_add_test(test_cli SOURCES test_cli.cpp LIBS Qt6::Core TIMEOUT 600)
target_compile_definitions(test_cli PRIVATE GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
add_dependencies(test_cli gaitstudio-cli)
