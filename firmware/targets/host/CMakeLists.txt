# hil_fw_host: the reference firmware as a host process attached to a bench link.
hil_add_program(hil_fw_host SOURCES main.cpp DEPS hil::firmware_link CLI11::CLI11)
