gs_add_test(test_task_pool SOURCES test_task_pool.cpp LIBS gs_common)
