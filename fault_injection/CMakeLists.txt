# Fault models, schedules, the injector, campaign specs and their expansion.
find_package(yaml-cpp REQUIRED)

hil_add_module(fault_injection
  SOURCES campaign.cpp fault_def.cpp injector.cpp window_clock.cpp
  PUBLIC_DEPS hil::sensors hil::firmware_iface
  PRIVATE_DEPS yaml-cpp)
