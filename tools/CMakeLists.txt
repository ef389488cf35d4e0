hil_add_program(hil_plant_demo SOURCES plant_demo.cpp DEPS hil::plant CLI11::CLI11)
hil_add_program(hil_dbc SOURCES hil_dbc.cpp DEPS hil::firmware_iface CLI11::CLI11)
hil_add_program(hil_link_echo SOURCES hil_link_echo.cpp DEPS hil::firmware_iface CLI11::CLI11)
