# gs_widgets: the Qt widgets of the studio. Each shows or edits what core computes and never
# writes engine state; see README.md.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent PrintSupport Svg)
find_package(QCustomPlotQt6 REQUIRED)

set(CMAKE_AUTOMOC ON)

add_library(gs_widgets STATIC
    common/last_folder.cpp
    common/plot_export.cpp
    common/chart_style.cpp
    view3d/orbit_camera.cpp
    view3d/robot_view.cpp
    view3d/robot_image_view.cpp
    view3d/robot_view_panel.cpp
    view3d/playback_controller.cpp
    view3d/playback_bar.cpp
    gait/live_simulator.cpp
    gait/gait_edits.cpp
    gait/gait_edit_model.cpp
    gait/gait_diagram_painter.cpp
    gait/gait_diagram_editor.cpp
    gait/gait_curve_editor.cpp
    gait/gait_feedback_bar.cpp
    gait/gait_editor_panel.cpp
    gait/gait_list_panel.cpp
    gait/gait_diagram_view.cpp
    evolution/fitness_chart.cpp
    evolution/campaign_chart.cpp
    evolution/experiment_plan.cpp
    evolution/evolution_runner.cpp
    evolution/cross_engine_text.cpp
    evolution/experiment_wizard.cpp
    evolution/wizard_setup_pages.cpp
    evolution/wizard_run_pages.cpp
    evolution/wizard_pages.h # moc: its pages live in wizard_setup_pages.cpp and wizard_run_pages.cpp
    reality_gap/reality_gap_runner.cpp
    reality_gap/experiment_table.cpp
    reality_gap/channel_chart.cpp
    reality_gap/error_heat_map.cpp
    reality_gap/diagnosis_view.cpp
    reality_gap/identification_view.cpp
    reality_gap/reality_gap_panel.cpp
    reality_gap/bench_replay_view.cpp
    reality_gap/bench_loop_view.cpp
    reality_gap/experiment_replay_view.cpp
    robot_link/safety_gate.cpp
    robot_link/robot_address_bar.cpp
    robot_link/link_status_view.cpp
    robot_link/joint_feedback_table.cpp
    robot_link/joint_trace_chart.cpp
    robot_link/jog_control.cpp
    robot_link/robot_gait_controls.cpp
    robot_link/robot_recording_box.cpp
    robot_link/robot_connection_panel.cpp
)
target_include_directories(gs_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gs_widgets
    PUBLIC gs_evaluation gs_evo gs_render gs_robot_scene gs_gait gs_sim gs_ident gs_safety
           gs_link_recording
           Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Svg
           QCustomPlotQt6::QCustomPlotQt6)
