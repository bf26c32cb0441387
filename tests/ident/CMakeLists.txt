# --- measurement data sets (gs_dataset) ---
gs_add_test(test_dataset SOURCES test_dataset.cpp LIBS gs_dataset)
# --- end gs_dataset ---
gs_add_test(test_replay SOURCES test_replay.cpp LIBS gs_ident)
gs_add_test(test_diagnose SOURCES test_diagnose.cpp LIBS gs_ident TIMEOUT 1500 LABELS nosan)
