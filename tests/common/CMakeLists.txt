# --- common (gs_common) ---
gs_add_test(test_task_pool SOURCES test_task_pool.cpp LIBS gs_common)
gs_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS gs_common)
gs_add_test(test_csv_lines SOURCES test_csv_lines.cpp LIBS gs_common)
