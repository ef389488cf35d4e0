# The STM32F4 firmware (firmware/targets/stm32f4), cross-built as a project of its own when
# Debian's arm-none-eabi toolchain is installed (scripts/setup.sh installs it), after this build
# has generated the firmware's message code from robot.dbc. Its ELFs land in build/stm32f4/.
find_program(HIL_ARM_GXX arm-none-eabi-g++)
if(NOT HIL_ARM_GXX)
  message(STATUS "arm-none-eabi-g++ not found: the STM32F4 firmware is not built (scripts/setup.sh installs it)")
  return()
endif()
include(ExternalProject)
set(HIL_STM32F4_DIR ${PROJECT_BINARY_DIR}/stm32f4)
ExternalProject_Add(hil_stm32f4
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware/targets/stm32f4
  BINARY_DIR ${HIL_STM32F4_DIR}
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/firmware/targets/stm32f4/arm-none-eabi.cmake
             -DHIL_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DHIL_GENERATED_DIR=${HIL_GENERATED_DIR}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  DEPENDS hil_firmware_core)  # its generated robot_messages.{hpp,cpp}
