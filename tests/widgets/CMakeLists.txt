# Widget and studio tests (offscreen platform, set by gs_add_test). Golden images live in
# golden/; failed comparisons write NAME.actual.png and NAME.diff.png to widgets-output/.
if(NOT TARGET gs_widgets OR NOT TARGET gaitstudio_app)
    return()
endif()
set(GS_WIDGETS_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/widgets-output")

gs_add_test(test_gait_editor SOURCES test_gait_editor.cpp LIBS gs_widgets TIMEOUT 120)
gs_add_test(test_wizard SOURCES test_wizard.cpp LIBS gaitstudio_app TIMEOUT 300)
# The cross-engine check in the studio: the Evolution dock's report and the wizard's
# "Evolve on MuJoCo, confirm on ODE" (each a few seconds).
gs_add_test(test_cross_engine_dock SOURCES test_cross_engine_dock.cpp LIBS gaitstudio_app TIMEOUT 120)
gs_add_test(test_wizard_mujoco SOURCES test_wizard_mujoco.cpp LIBS gaitstudio_app TIMEOUT 120)
gs_add_test(test_project SOURCES test_project.cpp LIBS gaitstudio_app)
gs_add_test(test_widget_golden SOURCES test_widget_golden.cpp LIBS gs_widgets TIMEOUT 120)
gs_add_test(test_event_loop SOURCES test_event_loop.cpp LIBS gs_widgets TIMEOUT 300 COST 42)
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_event_loop_mujoco PROGRAM test_event_loop ENV GS_TEST_ENGINE=mujoco
                    TIMEOUT 300)
endif()
gs_add_test(test_reality_gap SOURCES test_reality_gap.cpp LIBS gs_widgets TIMEOUT 900)
# The workbench on MuJoCo: compare, the identification headline, "Until none". Not the
# backlash refit (MuJoCo has no backlash) nor the bench data set (the bench's own ODE model).
if(TARGET gs_sim_mujoco)
    gs_add_test_run(test_reality_gap_mujoco PROGRAM test_reality_gap TIMEOUT 900
                    ENV GS_TEST_ENGINE=mujoco
                    ARGS compareShowsErrorsPerExperimentAndChannel
                         headlineShowsTheErrorSeenBeforeFallingToTheNewOne
                         diagnoseUntilNoneAdoptsTheFinalModel)
endif()
gs_add_test(test_experiment_replay SOURCES test_experiment_replay.cpp LIBS gs_widgets TIMEOUT 120)
if(TARGET gs_sim_mujoco) # the simulated robot of the replay, on MuJoCo (the ghost is measured)
    gs_add_test_run(test_experiment_replay_mujoco PROGRAM test_experiment_replay TIMEOUT 120
                    ENV GS_TEST_ENGINE=mujoco ARGS ghostToggleChangesTheImage)
endif()
gs_add_test(test_bench_workbench SOURCES test_bench_workbench.cpp LIBS gs_widgets TIMEOUT 120)
# Every chart's PNG/SVG/PDF/CSV export and the heat map as a colour map; the studio's drops,
# recent lists and Help windows.
gs_add_test(test_plot_export SOURCES test_plot_export.cpp LIBS gs_widgets TIMEOUT 180)
gs_add_test(test_studio_files SOURCES test_studio_files.cpp LIBS gaitstudio_app TIMEOUT 300)
# A campaign's summary over seeds as the paper's Fig. 14: the chart's lines, bands, legend and
# PNG export.
gs_add_test(test_campaign_chart SOURCES test_campaign_chart.cpp LIBS gs_widgets TIMEOUT 60)
# The Robot panel against gaitstudio-robotd (started by the test on a free loopback port).
if(TARGET gaitstudio-robotd)
    gs_add_test(test_robot_panel SOURCES test_robot_panel.cpp ../link/robotd_process.cpp
                LIBS gs_widgets Qt6::Network TIMEOUT 180)
    target_include_directories(test_robot_panel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../link)
    target_compile_definitions(test_robot_panel PRIVATE
        GS_ROBOTD_PATH="$<TARGET_FILE:gaitstudio-robotd>" GS_CLI_PATH=""
        GS_WIDGETS_OUTPUT_DIR="${GS_WIDGETS_OUTPUT_DIR}")
    add_dependencies(test_robot_panel gaitstudio-robotd)
    if(TARGET gs_sim_mujoco) # the panel against a virtual robot that simulates on MuJoCo
        gs_add_test_run(test_robot_panel_mujoco PROGRAM test_robot_panel TIMEOUT 180
                        ENV GS_TEST_ENGINE=mujoco)
    endif()
endif()
foreach(t test_gait_editor test_wizard test_cross_engine_dock test_wizard_mujoco test_project
        test_widget_golden test_event_loop test_bench_workbench test_reality_gap test_plot_export test_studio_files)
    target_compile_definitions(${t} PRIVATE GS_WIDGETS_OUTPUT_DIR="${GS_WIDGETS_OUTPUT_DIR}")
endforeach()

# The real QOpenGLWidget needs an X server: run under `xvfb-run -a`, skip without it.
add_executable(test_robot_view_gl test_robot_view_gl.cpp)
target_link_libraries(test_robot_view_gl PRIVATE Qt6::Test gs_widgets)
target_compile_definitions(test_robot_view_gl PRIVATE GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GS_WIDGETS_OUTPUT_DIR="${GS_WIDGETS_OUTPUT_DIR}")
find_program(GS_XVFB_RUN xvfb-run)
if(GS_XVFB_RUN)
    add_test(NAME test_robot_view_gl COMMAND ${GS_XVFB_RUN} -a $<TARGET_FILE:test_robot_view_gl>)
    set_tests_properties(test_robot_view_gl PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=xcb;GAITSTUDIO_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
else()
    # No xvfb-run: the test binary sees the offscreen platform and skips with the reason.
    add_test(NAME test_robot_view_gl COMMAND test_robot_view_gl)
    set_tests_properties(test_robot_view_gl PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;GAITSTUDIO_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
endif()
set_tests_properties(test_robot_view_gl PROPERTIES LABELS xvfb TIMEOUT 120)

# gaitstudio's command line: --chart (a campaign summary to a PNG) and a summary as the file
# argument, run as a user runs them (QImage reads the PNGs).
find_package(Qt6 REQUIRED COMPONENTS Gui)
gs_add_test(test_studio_command_line SOURCES test_studio_command_line.cpp LIBS Qt6::Gui TIMEOUT 300)
target_compile_definitions(test_studio_command_line PRIVATE
    GS_STUDIO_PATH="$<TARGET_FILE:gaitstudio>")
add_dependencies(test_studio_command_line gaitstudio)

# The whole main window rendered offscreen from the command line.
add_test(NAME gaitstudio_screenshot
         COMMAND gaitstudio --screenshot ${CMAKE_CURRENT_BINARY_DIR}/main-window.png)
set_tests_properties(gaitstudio_screenshot PROPERTIES TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;GAITSTUDIO_RESOURCES=${PROJECT_SOURCE_DIR}/resources")
