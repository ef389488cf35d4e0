find_package(yaml-cpp REQUIRED)

# Embed robot.dbc so the bench needs no data files at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/robot.dbc HIL_ROBOT_DBC)
configure_file(robot_dbc.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/robot_dbc.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS robot.dbc)

hil_add_module(firmware_iface
  SOURCES
    bench_signals.cpp
    bus_load.cpp
    can_frame.cpp
    catalogue.cpp
    dbc.cpp
    dbc_lexer.cpp
    dbc_parser.cpp
    dbc_parser_checks.cpp
    dbc_parser_sections.cpp
    dbc_writer.cpp
    frame_log.cpp
    inproc_transport.cpp
    kernel_frame.cpp
    link_url.cpp
    lockstep.cpp
    pcapng_writer.cpp
    posix_io.cpp
    serial_port.cpp
    slcan.cpp
    slcan_transport.cpp
    socketcan_transport.cpp
    transport.cpp
    unix_transport.cpp
    signal_codec.cpp
    signal_map.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/robot_dbc.cpp
  PUBLIC_DEPS hil::common
  PRIVATE_DEPS yaml-cpp)
