# gs_link_protocol: the robot link protocol codec, plain C++20 (no Qt).
# The Qt Network/SerialPort transports will be a second target, gs_link_transport, defined
# in transport/ (added below once that folder exists).
set(GS_LINK_PROTOCOL_SOURCES
    protocol.cpp
    crc16.cpp
    crc32.cpp
    messages.cpp
    frame.cpp
    decoder.cpp
    decoder_bench.cpp
)
add_library(gs_link_protocol STATIC ${GS_LINK_PROTOCOL_SOURCES})
target_link_libraries(gs_link_protocol PUBLIC gs_common)
set_target_properties(gs_link_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(transport)
add_subdirectory(recording)
