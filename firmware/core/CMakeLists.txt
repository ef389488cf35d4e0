# The reference firmware's portable core: no heap after start-up, no exceptions, no RTTI, no
# bench headers. Built here for the host; the STM32F4 target builds the same sources.
add_library(hil_firmware_core STATIC
  axis_kalman.cpp ball_map.cpp firmware.cpp guidance.cpp heading_filter.cpp local_frame.cpp
  lockstep.cpp messages.cpp mission.cpp nn_pid.cpp planners.cpp pose_estimator.cpp route.cpp
  run_loops.cpp stereo_locator.cpp track_monitor.cpp)
add_library(hil::firmware_core ALIAS hil_firmware_core)
target_include_directories(hil_firmware_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hil_firmware_core PRIVATE -fno-exceptions -fno-rtti)
hil_target_defaults(hil_firmware_core)
