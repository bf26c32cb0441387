gs_add_test(test_evaluation SOURCES test_evaluation.cpp LIBS gs_evo TIMEOUT 900 LABELS nosan COST 39)
# The engine-independent functions again on the MuJoCo engine, when it is built.
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_evaluation_mujoco PROGRAM test_evaluation ENV GS_TEST_ENGINE=mujoco
                    LABELS nosan
                    ARGS handTripodWalksStraightAndFeasibly unsafeGaitIsJudgedUnfit
                         paperFitnessIsDistanceOverTimeFeasibleOrNot
                         shortStage6RunIsAFeasibleTripodOnAnyThreadCount)
endif()
