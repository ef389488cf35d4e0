# The bench: the closed loop of plant, sensors and firmware (scenarios, checks and reports follow).
hil_add_module(bench
  SOURCES actuation.cpp closed_loop.cpp sensor_frames.cpp
  PUBLIC_DEPS hil::sensors hil::firmware_iface
  PRIVATE_DEPS hil::firmware_link)
