hil_add_program(hil_perf_plant SOURCES plant_step_bench.cpp DEPS hil::plant benchmark::benchmark)
