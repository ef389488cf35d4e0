include(GoogleTest)

# hil_add_test(NAME SOURCES ... DEPS ... LABELS ...): one GoogleTest program per module; every
# test case becomes its own ctest entry carrying the labels.
function(hil_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  hil_add_program(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

hil_add_test(hil_common_tests
  SOURCES common/sim_time_test.cpp common/random_test.cpp
  DEPS hil::common
  LABELS common)

# Runs the determinism scenario in a fresh process and prints its truth hash.
hil_add_program(hil_determinism_probe
  SOURCES plant/determinism_probe.cpp plant/determinism_scenario.cpp
  DEPS hil::plant)
target_include_directories(hil_determinism_probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

hil_add_test(hil_plant_tests
  SOURCES
    plant/arena_test.cpp
    plant/ball_test.cpp
    plant/ball_flight_test.cpp
    plant/chassis_test.cpp
    plant/collector_test.cpp
    plant/determinism_scenario.cpp
    plant/determinism_test.cpp
    plant/motor_test.cpp
    plant/plant_def_test.cpp
    plant/serve_test.cpp
    plant/storage_test.cpp
  DEPS hil::plant
  LABELS plant)
target_compile_definitions(hil_plant_tests PRIVATE
  HIL_DETERMINISM_PROBE="$<TARGET_FILE:hil_determinism_probe>")
add_dependencies(hil_plant_tests hil_determinism_probe)

hil_add_test(hil_sensors_tests
  SOURCES
    plant/sensors/camera_test.cpp
    plant/sensors/encoders_test.cpp
    plant/sensors/geodesy_test.cpp
    plant/sensors/gnss_test.cpp
    plant/sensors/imu_test.cpp
    plant/sensors/laser_test.cpp
    plant/sensors/sensor_suite_test.cpp
  DEPS hil::sensors
  LABELS sensors)
target_include_directories(hil_sensors_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plant)

hil_add_test(hil_firmware_iface_tests
  SOURCES
    firmware_iface/bus_load_test.cpp
    firmware_iface/catalogue_test.cpp
    firmware_iface/dbc_parser_test.cpp
    firmware_iface/signal_codec_test.cpp
    firmware_iface/slcan_test.cpp
    firmware_iface/transport_contract_test.cpp
  DEPS hil::firmware_iface util
  LABELS firmware_iface)

add_test(NAME ArchitectureDependenciesPointOneWay
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(ArchitectureDependenciesPointOneWay PROPERTIES LABELS architecture)
