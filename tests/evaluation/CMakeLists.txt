gs_add_test(test_evaluation SOURCES test_evaluation.cpp LIBS gs_evo TIMEOUT 900 LABELS nosan)
