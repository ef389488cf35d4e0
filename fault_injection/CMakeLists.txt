# Fault models, schedules, the injector, campaign specs and their expansion.
find_package(yaml-cpp REQUIRED)

hil_add_module(fault_injection
  SOURCES actuator_faults.cpp campaign.cpp fault_def.cpp fault_schedule.cpp frame_faults.cpp injector.cpp line_faults.cpp sensor_faults.cpp
    window_clock.cpp
  PUBLIC_DEPS hil::sensors hil::firmware_iface
  PRIVATE_DEPS yaml-cpp)
