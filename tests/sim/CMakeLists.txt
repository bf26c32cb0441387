gs_add_test(test_sim SOURCES test_sim.cpp LIBS gs_sim)
