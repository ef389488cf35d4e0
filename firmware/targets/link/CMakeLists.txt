# The reference firmware on a bench link: the core with a HAL over firmware_iface's transports.
# Used by the host process (firmware/targets/host) and, in-process, by the bench.
hil_add_module(firmware_link
  SOURCES link_hal.cpp linked_firmware.cpp
  PUBLIC_DEPS hil::firmware_core hil::firmware_iface)
