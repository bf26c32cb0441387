gs_add_test(test_sim SOURCES test_sim.cpp LIBS gs_sim)
# The engine-independent functions of test_sim again on the MuJoCo engine, when it is built.
# Not coxaStepFollowsEq1 (the MuJoCo servo's saturated response is slower, mujoco_xml.h) nor
# tripodWalksForward (its distance is the ODE data set's).
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_sim_mujoco PROGRAM test_sim ENV GS_TEST_ENGINE=mujoco
                    ARGS settlesOnPointFeet deterministicAndResettable
                         standingStillIsFeasible theLastControlStepIsJudgedToo
                         zeroOrNegativeDurationIsRefused lyingDownIsAFall latencyShiftsTheResponse)
endif()
gs_add_test(test_servo SOURCES test_servo.cpp LIBS gs_sim)
gs_add_test(test_bench_sim SOURCES test_bench_sim.cpp LIBS gs_sim)
gs_add_test(test_effect_names SOURCES test_effect_names.cpp LIBS gs_sim)
gs_add_test(test_engine SOURCES test_engine.cpp LIBS gs_evaluation)
# One test per effect that has its own (test_effect_<name>.cpp): adding an effect's test
# touches no build file.
file(GLOB effect_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_effect_*.cpp)
list(REMOVE_ITEM effect_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_effect_names.cpp)
foreach(source ${effect_tests})
    get_filename_component(name ${source} NAME_WE)
    gs_add_test(${name} SOURCES ${source} LIBS gs_sim)
endforeach()
gs_add_test(test_ragno_dc_servo SOURCES test_ragno_dc_servo.cpp LIBS gs_sim)
