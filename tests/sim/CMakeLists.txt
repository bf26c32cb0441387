gs_add_test(test_sim SOURCES test_sim.cpp LIBS gs_sim)
gs_add_test(test_servo SOURCES test_servo.cpp LIBS gs_sim)
gs_add_test(test_bench_sim SOURCES test_bench_sim.cpp LIBS gs_sim)
