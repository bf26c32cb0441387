gs_add_test(test_evo SOURCES test_evo.cpp LIBS gs_evo)
# Evolution on the MuJoCo engine, when it is built.
if(TARGET gs_sim_mujoco)
    gs_add_test(test_evo_mujoco SOURCES test_evo_mujoco.cpp LIBS gs_evo)
endif()
