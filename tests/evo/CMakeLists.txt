gs_add_test(test_evo SOURCES test_evo.cpp LIBS gs_evo)
