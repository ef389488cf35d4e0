find_package(yaml-cpp REQUIRED)

# Embed robot.dbc so the bench needs no data files at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/robot.dbc HIL_ROBOT_DBC)
configure_file(robot_dbc.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/robot_dbc.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS robot.dbc)

# The DBC layer: the model, its reader and codec, frames and their logs, the code generators.
# It needs no generated code, so hil_dbc (tools/) links it alone and generates the rest.
hil_add_module(fwif_dbc
  SOURCES
    bus_load.cpp
    can_frame.cpp
    codegen_bench.cpp
    codegen_c.cpp
    codegen_cpp.cpp
    codegen_model.cpp
    dbc.cpp
    dbc_lexer.cpp
    dbc_parser.cpp
    frame_log.cpp
    pcapng_writer.cpp
    signal_codec.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/robot_dbc.cpp
  PUBLIC_DEPS hil::common)

hil_add_module(firmware_iface
  SOURCES
    bench_signals.cpp
    catalogue.cpp
    inproc_transport.cpp
    kernel_frame.cpp
    link_url.cpp
    lockstep.cpp
    posix_io.cpp
    serial_port.cpp
    slcan.cpp
    slcan_transport.cpp
    socketcan_transport.cpp
    transport.cpp
    unix_transport.cpp
    signal_map.cpp
  PUBLIC_DEPS hil::fwif_dbc hil::common
  PRIVATE_DEPS yaml-cpp)
