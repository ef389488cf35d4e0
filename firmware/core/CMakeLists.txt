# The reference firmware's portable core: no heap after start-up, no exceptions, no RTTI, no
# bench headers. Built here for the host; the STM32F4 target builds the same sources. Its
# message code is generated from robot.dbc at build time (hil_dbc generate --lang cpp).
set(gen ${HIL_GENERATED_DIR}/firmware/core)
add_custom_command(
  OUTPUT ${gen}/robot_messages.hpp ${gen}/robot_messages.cpp
  COMMAND hil_dbc generate ${PROJECT_SOURCE_DIR}/firmware_iface/robot.dbc --lang cpp --out ${gen}
          --name robot_messages --namespace fw::msg --include-prefix firmware/core
  DEPENDS ${PROJECT_SOURCE_DIR}/firmware_iface/robot.dbc hil_dbc
  COMMENT "Generating firmware/core's message code from robot.dbc"
  VERBATIM)
add_library(hil_firmware_core STATIC
  axis_kalman.cpp ball_map.cpp firmware.cpp guidance.cpp heading_filter.cpp local_frame.cpp
  lockstep.cpp mission.cpp nn_pid.cpp planners.cpp pose_estimator.cpp route.cpp
  run_loops.cpp stereo_locator.cpp track_monitor.cpp ${gen}/robot_messages.cpp ${gen}/robot_messages.hpp)
add_library(hil::firmware_core ALIAS hil_firmware_core)
target_include_directories(hil_firmware_core PUBLIC ${PROJECT_SOURCE_DIR} ${HIL_GENERATED_DIR})
target_compile_options(hil_firmware_core PRIVATE -fno-exceptions -fno-rtti)
hil_target_defaults(hil_firmware_core)
