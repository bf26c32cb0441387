# gs_widgets: the Qt widgets of the studio. Each shows or edits what core computes and never
# writes engine state; see README.md.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)

set(CMAKE_AUTOMOC ON)

add_library(gs_widgets STATIC
    orbit_camera.cpp
    robot_view.cpp
    robot_image_view.cpp
    robot_view_panel.cpp
    playback_controller.cpp
    playback_bar.cpp
    live_simulator.cpp
    gait_edits.cpp
    gait_edit_model.cpp
    gait_diagram_painter.cpp
    gait_diagram_editor.cpp
    gait_curve_editor.cpp
    gait_feedback_bar.cpp
    gait_editor_panel.cpp
    gait_list_panel.cpp
    fitness_chart.cpp
    experiment_plan.cpp
    evolution_runner.cpp
    gait_diagram_view.cpp
    experiment_wizard.cpp
    wizard_setup_pages.cpp
    wizard_run_pages.cpp
    reality_gap_runner.cpp
    experiment_table.cpp
    channel_chart.cpp
    error_heat_map.cpp
    diagnosis_view.cpp
    identification_view.cpp
    reality_gap_panel.cpp
    safety_gate.cpp
    robot_address_bar.cpp
    link_status_view.cpp
    joint_feedback_table.cpp
    joint_trace_chart.cpp
    jog_control.cpp
    robot_gait_controls.cpp
    robot_recording_box.cpp
    robot_connection_panel.cpp
    experiment_replay_view.cpp
    wizard_pages.h # moc: its pages live in wizard_setup_pages.cpp and wizard_run_pages.cpp
)
target_include_directories(gs_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gs_widgets
    PUBLIC gs_evaluation gs_evo gs_render gs_robot_scene gs_gait gs_sim gs_ident gs_safety
           gs_link_recording
           Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent
           QCustomPlotQt6::QCustomPlotQt6)
