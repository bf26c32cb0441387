gs_add_test(test_gait SOURCES test_gait.cpp LIBS gs_gait)
