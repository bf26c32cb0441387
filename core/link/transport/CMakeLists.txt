# gs_link_transport: the byte-stream transports to the robot (TCP; serial lines, which is how
# a Bluetooth SPP link shows up, /dev/rfcomm*) and the protocol client over them. The only
# target under core/ that uses Qt (Core, Network, SerialPort); the codec stays Qt-free.
find_package(Qt6 REQUIRED COMPONENTS Core Network SerialPort GLOBAL)

add_library(gs_link_transport STATIC
    transport.cpp
    transport_url.cpp
    tcp_transport.cpp
    serial_transport.cpp
    link_stats.cpp
    resyncing_decoder.cpp
    upload_machine.cpp
    command_tracker.cpp
    robot_client.cpp
    link_text.cpp
)
target_link_libraries(gs_link_transport PUBLIC gs_link_protocol Qt6::Core Qt6::Network
                      Qt6::SerialPort)
set_target_properties(gs_link_transport PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
