hil_add_program(hil_plant_demo SOURCES plant_demo.cpp DEPS hil::plant CLI11::CLI11)
