# The Debian package: cpack in this build folder, unpacked into a throw-away root, the installed
# programs run from there on the installed data (packaging/CMakeLists.txt).
if(GS_SANITIZE OR NOT GS_BUILD_GUI)
    return()
endif()
add_test(NAME package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CPACK_COMMAND} ${PROJECT_VERSION})
set_tests_properties(package PROPERTIES LABELS package TIMEOUT 900)
