# The reference firmware for the STM32F407 (Cortex-M4F), cross-built with arm-none-eabi-gcc and
# newlib: a project of its own, configured by the main build (cmake/Stm32f4Target.cmake) when the
# cross compiler is present, with the message code the host build generated from robot.dbc.
#   cmake -S firmware/targets/stm32f4 -B build-stm32 -DCMAKE_TOOLCHAIN_FILE=firmware/targets/stm32f4/arm-none-eabi.cmake \
#         -DHIL_SOURCE_DIR=$PWD -DHIL_GENERATED_DIR=$PWD/build/generated
cmake_minimum_required(VERSION 3.25)
project(hil_stm32f4 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
if(NOT HIL_SOURCE_DIR OR NOT HIL_GENERATED_DIR)
  message(FATAL_ERROR "set HIL_SOURCE_DIR (the repository) and HIL_GENERATED_DIR (the host build's generated/)")
endif()

set(core ${HIL_SOURCE_DIR}/firmware/core)
add_library(fw_core STATIC
  ${core}/axis_kalman.cpp ${core}/ball_map.cpp ${core}/firmware.cpp ${core}/guidance.cpp
  ${core}/heading_filter.cpp ${core}/local_frame.cpp ${core}/lockstep.cpp ${core}/mission.cpp
  ${core}/nn_pid.cpp ${core}/planners.cpp ${core}/pose_estimator.cpp ${core}/route.cpp
  ${core}/run_loops.cpp ${core}/stereo_locator.cpp ${core}/track_monitor.cpp
  ${HIL_GENERATED_DIR}/firmware/core/robot_messages.cpp)
add_library(board STATIC board.cpp link_codecs.cpp semihosting.cpp startup.cpp usart.cpp usart_link_hal.cpp)
foreach(t fw_core board)
  target_include_directories(${t} PUBLIC ${HIL_SOURCE_DIR} ${HIL_GENERATED_DIR})
  target_compile_options(${t} PRIVATE -O2 -ffp-contract=off -ffunction-sections -fdata-sections
                         -Wall -Wextra -Wconversion -Wshadow -Wdouble-promotion -Werror)
endforeach()

set(ld ${CMAKE_CURRENT_SOURCE_DIR}/stm32f407.ld)
# An ELF for QEMU's netduinoplus2, with its .bin and a size report (text = flash, data + bss = RAM).
function(hil_stm32f4_elf name)
  add_executable(${name}.elf ${ARGN})
  target_link_libraries(${name}.elf PRIVATE fw_core board m)
  target_link_options(${name}.elf PRIVATE -T${ld} -nostartfiles -Wl,-Map=${name}.map)
  set_target_properties(${name}.elf PROPERTIES LINK_DEPENDS ${ld})
  target_compile_options(${name}.elf PRIVATE -O2 -Wall -Wextra -Werror)
  add_custom_command(TARGET ${name}.elf POST_BUILD
    COMMAND arm-none-eabi-objcopy -O binary ${name}.elf ${name}.bin
    COMMAND arm-none-eabi-size ${name}.elf
    VERBATIM)
endfunction()
# The reference firmware, its link SLCAN on USART1 (firmware_main.cpp).
hil_stm32f4_elf(hil_stm32f4_firmware firmware_main.cpp)
# The core on the real ISA, exiting QEMU with its verdict (self_test.cpp).
hil_stm32f4_elf(hil_stm32f4_self_test self_test.cpp kernel_timing.cpp)
# Built to fault: the fault handler's report and exit status (fault_test.cpp).
hil_stm32f4_elf(hil_stm32f4_fault_test fault_test.cpp)
