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
    dbc_parser_checks.cpp
    dbc_parser_sections.cpp
    dbc_writer.cpp
    asc_writer.cpp
    frame_log.cpp
    pcapng_writer.cpp
    signal_codec.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/robot_dbc.cpp
  PUBLIC_DEPS hil::common)

# The bench's group table and typed views, generated from robot.dbc at build time (build tree
# only, never committed); an edit of robot.dbc or of the generator regenerates them.
set(gen ${HIL_GENERATED_DIR}/firmware_iface)
add_custom_command(
  OUTPUT ${gen}/bench_groups.hpp ${gen}/bench_groups_views.hpp ${gen}/bench_groups.cpp
  COMMAND hil_dbc generate ${CMAKE_CURRENT_SOURCE_DIR}/robot.dbc --lang bench --out ${gen}
  DEPENDS robot.dbc hil_dbc
  COMMENT "Generating the bench's signal groups from robot.dbc"
  VERBATIM)

hil_add_module(firmware_iface
  SOURCES
    byte_stream_transport.cpp
    catalogue.cpp
    cobs_frames.cpp
    cobs_transport.cpp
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
    ${gen}/bench_groups.cpp
    ${gen}/bench_groups.hpp
    ${gen}/bench_groups_views.hpp
  PUBLIC_DEPS hil::fwif_dbc hil::common
  PRIVATE_DEPS yaml-cpp)
target_include_directories(hil_firmware_iface PUBLIC ${HIL_GENERATED_DIR})
