# Fault models, schedules and the injector (campaign specs and their expansion follow).
hil_add_module(fault_injection
  SOURCES fault_def.cpp injector.cpp window_clock.cpp
  PUBLIC_DEPS hil::sensors hil::firmware_iface)
