gs_add_test(test_evo SOURCES test_evo.cpp LIBS gs_evo)
# Evolution on the MuJoCo engine, when it is built.
if(TARGET gs_sim_mujoco)
    gs_add_test(test_evo_mujoco SOURCES test_evo_mujoco.cpp LIBS gs_evo)
endif()
# A campaign's files: history CSV, the summary over seeds (Fig. 14) and its reading.
gs_add_test(test_campaign_summary SOURCES test_campaign_summary.cpp LIBS gs_evo)
