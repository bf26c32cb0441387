# gs_link_recording: recording measurement data sets from the robot over the link (Qt Core,
# through gs_link_transport), shared by gaitstudio-cli robot record and the studio's Robot
# panel.
add_library(gs_link_recording STATIC
    row_assembler.cpp
    recording_plan.cpp
    experiment_recording.cpp
    recording_queue.cpp
)
target_link_libraries(gs_link_recording PUBLIC gs_link_transport gs_dataset gs_gait)
set_target_properties(gs_link_recording PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
