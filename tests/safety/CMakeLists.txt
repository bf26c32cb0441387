gs_add_test(test_safety SOURCES test_safety.cpp LIBS gs_safety TIMEOUT 300)

# check-gait and the safety gate of robot upload/play, through gaitstudio-cli (and robotd).
if(TARGET gaitstudio-cli AND TARGET gaitstudio-robotd)
    gs_add_test(test_check_gait_cli SOURCES test_check_gait_cli.cpp ../link/robotd_process.cpp
                LIBS gs_gait Qt6::Network TIMEOUT 300)
    target_include_directories(test_check_gait_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../link)
    target_compile_definitions(test_check_gait_cli PRIVATE
        GS_ROBOTD_PATH="$<TARGET_FILE:gaitstudio-robotd>"
        GS_CLI_PATH="$<TARGET_FILE:gaitstudio-cli>")
    add_dependencies(test_check_gait_cli gaitstudio-cli gaitstudio-robotd)
endif()
# The same checks of a gait before a robot, on the MuJoCo engine, when it is built. Not
# handTripodPasses: it also asks that the centre of mass never leaves the support polygon,
# and on MuJoCo's soft contact a foot's support ends earlier, so the tripod leaves it by
# 38.8 mm for 0.04 s at step 10 (safe, with that warning).
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_safety_mujoco PROGRAM test_safety ENV GS_TEST_ENGINE=mujoco
                    ARGS outOfRangeReferenceFails tooFastJumpFails gaitThatFallsFails
                         stabilityMarginGeometry cancelStopsTheCheck)
endif()
