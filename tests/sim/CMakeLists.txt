gs_add_test(test_sim SOURCES test_sim.cpp LIBS gs_sim)
gs_add_test(test_servo SOURCES test_servo.cpp LIBS gs_sim)
gs_add_test(test_bench_sim SOURCES test_bench_sim.cpp LIBS gs_sim)
gs_add_test(test_effect_names SOURCES test_effect_names.cpp LIBS gs_sim)
# One test per effect that has its own (test_effect_<name>.cpp): adding an effect's test
# touches no build file.
file(GLOB effect_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_effect_*.cpp)
list(REMOVE_ITEM effect_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_effect_names.cpp)
foreach(source ${effect_tests})
    get_filename_component(name ${source} NAME_WE)
    gs_add_test(${name} SOURCES ${source} LIBS gs_sim)
endforeach()
gs_add_test(test_ragno_dc_servo SOURCES test_ragno_dc_servo.cpp LIBS gs_sim)
