# --- measurement data sets (gs_dataset) ---
foreach(t test_dataset_manifest test_dataset_csv test_dataset_recorder)
    gs_add_test(${t} SOURCES ${t}.cpp dataset_test_support.h LIBS gs_dataset)
endforeach()
gs_add_test(test_dataset SOURCES test_dataset.cpp dataset_test_support.h LIBS gs_dataset
            ARGS loadsBacklashExample acceptsPathToDatasetJson savesNaNAsEmptyAndReadsBack
                 saveRejectsInconsistentData knownChannels)
gs_add_test_run(test_dataset_shared PROGRAM test_dataset NEEDS_SHARED
                ARGS loadsBaselineExample roundTripBaseline)
gs_add_test(test_bench_log SOURCES test_bench_log.cpp dataset_test_support.h LIBS gs_dataset
            ARGS readsTheLogLayout roundTripKeepsEveryValue idsAreUniqueAndFileSafe
                 malformedLogsNameFileKeyAndValue nanTokensAreNamed benchEntryNeedsItsConditions)
gs_add_test_run(test_bench_log_shared PROGRAM test_bench_log NEEDS_SHARED ARGS allSharedLogsImport)
# --- end gs_dataset ---
gs_add_test(test_replay SOURCES test_replay.cpp LIBS gs_ident
            ARGS synthesizedDataReplaysExactly noiseIsSeededAndSized)
gs_add_test_run(test_replay_shared PROGRAM test_replay NEEDS_SHARED
                ARGS standardExperimentsMatchTheSharedData baselineReplaysWithinNoise)
gs_add_test(test_objective SOURCES test_objective.cpp LIBS gs_ident)
gs_add_test(test_compass_search SOURCES test_compass_search.cpp LIBS gs_ident)
gs_add_test(test_profile_check SOURCES test_profile_check.cpp LIBS gs_ident)
# The engine-independent replay and scoring tests again on the MuJoCo engine, when it is built
# (the shared baseline was made by an ODE simulator: test_replay_shared stays on ODE).
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_replay_mujoco PROGRAM test_replay ENV GS_TEST_ENGINE=mujoco
                    ARGS synthesizedDataReplaysExactly noiseIsSeededAndSized)
    gs_add_test_run(test_objective_mujoco PROGRAM test_objective ENV GS_TEST_ENGINE=mujoco)
    gs_add_test_run(test_identify_mujoco PROGRAM test_diagnose ENV GS_TEST_ENGINE=mujoco
                    LABELS nosan ARGS identifyRecoversServoParameters)
endif()
# The synthesized 40 ms latency is a long test: CI names a hidden 40 ms latency end to end
# through the robot link instead (test_robot_diagnose), the same check by a longer road.
# The loop's second diagnosis over every candidate (backlash added: `none`) is a long test;
# CI closes the loop with the candidates that compete for the same residual
# (test_diagnose_channels: a sensor offset, then `none`).
gs_add_test(test_diagnose SOURCES test_diagnose.cpp LIBS gs_ident TIMEOUT 1500 LABELS nosan COST 220
            ARGS backlashExampleNamesBacklash identifyRecoversServoParameters)
gs_add_test_run(test_diagnose_loop PROGRAM test_diagnose LABELS long TIMEOUT 1500
                ARGS backlashExampleNamesBacklash loopClosesOnTheBacklashExample)
gs_add_test_run(test_diagnose_baseline PROGRAM test_diagnose ARGS baselineExampleGetsNone
                LABELS nosan TIMEOUT 1500 COST 206 NEEDS_SHARED)
gs_add_test_run(test_diagnose_latency PROGRAM test_diagnose ARGS hiddenLatencyIsNamed
                LABELS long TIMEOUT 900)
gs_add_test(test_diagnose_channels SOURCES test_diagnose_channels.cpp LIBS gs_ident TIMEOUT 900
            LABELS nosan COST 285)
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_diagnose_loop_mujoco PROGRAM test_diagnose_channels LABELS nosan
                    ENV GS_TEST_ENGINE=mujoco TIMEOUT 600
                    ARGS sensorOffsetIsNamedOnItsOwnChannelAndTheLoopCloses)
endif()
# The confusion table of issue 3: every effect x 3 seeds (+ none), all candidates. Hours of CPU
# in one test function, so QtTest's function timeout is the test's own 4 h:
# `ctest -L long -R confusion`. CI runs the quick version below on the same code.
# It passes when 85 % of the cases are named right (measured: README; 17 of 30 on the scored
# channels before the all-channel default).
gs_add_test(test_diagnose_confusion SOURCES test_diagnose_confusion.cpp hidden_effects.h
            LIBS gs_ident
            TIMEOUT 14400 LABELS long
            ENV GS_CONFUSION_MIN_CORRECT=0.85 QTEST_FUNCTION_TIMEOUT=14400000)
# The quick version for CI: one seed of an effect seen on the stand and on the floor, diagnosed
# against every candidate that acts on the joints (test_diagnose covers the backlash example
# and none against all; test_robot_diagnose a hidden effect recorded through the robot link).
# The floor-only candidates are left to the long table: the two contact effects were a third of
# the CPU, and the payload's fit took 64 of the 161 s of the other eight (the test prints each
# candidate's fit time). It also asks for issue 13's parameter criteria: the estimate within
# 20 % of the truth, and not left on a start point (the weak servo's torque stayed on its
# default, 0.45 N m for a true 0.41, until its fit became a compass search).
gs_add_test_run(test_diagnose_effects PROGRAM test_diagnose_confusion LABELS nosan TIMEOUT 1500
                COST 90
                ENV GS_CONFUSION_SEEDS=1 GS_CONFUSION_EFFECTS=weak_servo
                    GS_CONFUSION_CANDIDATES=weak_servo,joint_friction,gear_compliance,latency,backlash,deadband,sensor_offset
                    GS_CONFUSION_MAX_MEDIAN_ERROR=0.2 GS_CONFUSION_NONE_ON_A_START_POINT=1)
# Two hidden effects at once (issue 13): the diagnosis loop names both, in order, then `none`.
# `ctest -L long -R pairs`: twelve pairs x 2 seeds over every candidate (hours of CPU).
gs_add_test(test_diagnose_pairs SOURCES test_diagnose_pairs.cpp hidden_effects.h LIBS gs_ident
            TIMEOUT 43200 LABELS long ENV QTEST_FUNCTION_TIMEOUT=43200000)
# A diverging stand leg, NaN in the measurement vs in the simulation, a fatal ODE error.
gs_add_test(test_diverging SOURCES test_diverging.cpp LIBS gs_ident TIMEOUT 600
            ENV LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-ode-abandoned-world.supp
            ARGS standLegDivergenceIsCaught compareGivesALargeError
                 nanInTheMeasurementIsSkippedAndCounted nanInTheSimulationIsAFailedReplay
                 odeErrorFailsOneReplay)
# The same with whole fits (identify, diagnose, 1 vs 2 threads): too slow under the sanitizers.
gs_add_test_run(test_diverging_fits PROGRAM test_diverging LABELS nosan TIMEOUT 900
                ARGS identifyGivesALargeError diagnoseGivesALargeError
                     identifyAndDiagnoseIndependentOfThreads)
# On MuJoCo, what does not depend on the engine: NaN in the measurement and in the simulation,
# and identify and diagnose alike on 1 and 2 threads. Not the divergence (an over-relaxed ERP
# is ODE's solver; the MuJoCo servo is integrated implicitly and cannot be made to diverge by
# a model parameter) nor ODE's own fatal checks.
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_diverging_mujoco PROGRAM test_diverging LABELS nosan TIMEOUT 900
                    ENV GS_TEST_ENGINE=mujoco
                    ARGS nanInTheMeasurementIsSkippedAndCounted nanInTheSimulationIsAFailedReplay
                         identifyAndDiagnoseIndependentOfThreads)
endif()
gs_add_test(test_bench_compare SOURCES test_bench_compare.cpp LIBS gs_ident
            ARGS aModelReproducesItsOwnData commandDelayShiftsTheResponse
                 goalRateLimitTurnsAStepIntoARamp identifyRecoversAKnownServo notABenchExperiment)
gs_add_test_run(test_bench_compare_shared PROGRAM test_bench_compare NEEDS_SHARED
                ARGS publishedFitsOnTheSharedLogs)
# Honest intervals: identifiable intervals cover the truth on data from random known models.
# CI: 2 data sets (no miss allowed); `ctest -L long -R coverage`: the 20 of issue 12 (17 of 20).
gs_add_test(test_interval_coverage SOURCES test_interval_coverage.cpp LIBS gs_ident
            TIMEOUT 900 LABELS nosan ENV GS_COVERAGE_SETS=2)
gs_add_test_run(test_interval_coverage_20 PROGRAM test_interval_coverage LABELS long
                TIMEOUT 14400 ENV GS_COVERAGE_SETS=20 QTEST_FUNCTION_TIMEOUT=14400000)
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_interval_coverage_mujoco PROGRAM test_interval_coverage LABELS nosan
                    TIMEOUT 900 ENV GS_COVERAGE_SETS=2 GS_TEST_ENGINE=mujoco)
endif()
# Table 1 (paper section 6.2): forward speeds before and after over repetitions.
gs_add_test(test_table1 SOURCES test_table1.cpp LIBS gs_ident TIMEOUT 600)
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_table1_mujoco PROGRAM test_table1 ENV GS_TEST_ENGINE=mujoco TIMEOUT 600)
endif()
gs_add_test(test_bench_diagnose SOURCES test_bench_diagnose.cpp LIBS gs_ident)
# The bench rows of the confusion table (issue 13): each servo friction law (and none) hidden
# in synthesized bench logs, 3 seeds: `ctest -L long -R bench_confusion` (figures:
# docs/measurements/2026-12-21-bench-confusion.md). CI: one law, one seed, smaller fit budgets
# (60 evaluations per candidate, 200 per re-identification; about 10 s).
gs_add_test(test_bench_confusion SOURCES test_bench_confusion.cpp bench_synth_support.h
            LIBS gs_ident TIMEOUT 7200 LABELS long ENV QTEST_FUNCTION_TIMEOUT=7200000)
gs_add_test_run(test_bench_confusion_ci PROGRAM test_bench_confusion LABELS nosan
                ENV GS_BENCH_CONFUSION_SEEDS=1 GS_BENCH_CONFUSION_EFFECTS=coulomb_viscous
                    GS_BENCH_CONFUSION_CANDIDATE_EVALUATIONS=60
                    GS_BENCH_CONFUSION_REFIT_EVALUATIONS=200)
