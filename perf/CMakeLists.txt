hil_add_program(hil_perf_plant SOURCES plant_step_bench.cpp DEPS hil::plant benchmark::benchmark)
hil_add_program(hil_perf_sensors SOURCES sensors_bench.cpp DEPS hil::sensors benchmark::benchmark)
hil_add_program(hil_perf_firmware_iface SOURCES firmware_iface_bench.cpp
  DEPS hil::firmware_iface hil::firmware_core hil::firmware_link benchmark::benchmark util)
hil_add_program(hil_perf_firmware SOURCES firmware_bench.cpp
  DEPS hil::bench hil::firmware_link hil::firmware_core benchmark::benchmark)
hil_add_program(hil_perf_bench SOURCES bench_loop_bench.cpp
  DEPS hil::bench hil::firmware_link benchmark::benchmark)
target_compile_definitions(hil_perf_bench PRIVATE HIL_FW_HOST="$<TARGET_FILE:hil_fw_host>")
add_dependencies(hil_perf_bench hil_fw_host)
hil_add_program(hil_perf_dbc SOURCES dbc_parse_bench.cpp DEPS hil::firmware_iface benchmark::benchmark)
hil_add_program(hil_perf_delivery SOURCES delivery_bench.cpp
  DEPS hil::bench hil::firmware_link benchmark::benchmark)
target_compile_definitions(hil_perf_delivery PRIVATE HIL_FW_HOST="$<TARGET_FILE:hil_fw_host>" HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hil_perf_delivery hil_fw_host)
