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
  SOURCES common/sim_time_test.cpp common/random_test.cpp common/yaml_archive_test.cpp common/config_doc_test.cpp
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
    firmware_iface/bench_views_test.cpp
    firmware_iface/bus_load_test.cpp
    firmware_iface/catalogue_test.cpp
    firmware_iface/cobs_frames_test.cpp
    firmware_iface/dbc_corpus_test.cpp
    firmware_iface/dbc_parser_test.cpp
    firmware_iface/frame_log_test.cpp
    firmware_iface/lockstep_test.cpp
    firmware_iface/serial_framings_test.cpp
    firmware_iface/signal_codec_test.cpp
    firmware_iface/slcan_test.cpp
    firmware_iface/transport_contract_test.cpp
    # The STM32F4 firmware's own codecs (board-free), read against the bench's.
    ${PROJECT_SOURCE_DIR}/firmware/targets/stm32f4/link_codecs.cpp
  DEPS hil::firmware_iface hil::firmware_core hil::firmware_link util
  LABELS firmware_iface)
target_compile_definitions(hil_firmware_iface_tests PRIVATE HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Code `hil_dbc generate` writes for robot.dbc and for a user's DBC (user_ecu.dbc), checked
# against the bench's codec: C99 (built as C, strictly) and C++ for the user's DBC; the C is also
# built for the Cortex-M4F (label cross). Generated into the build tree, like the firmware's.
enable_language(C)
set(gen ${HIL_GENERATED_DIR}/tests)
set(robot_dbc ${PROJECT_SOURCE_DIR}/firmware_iface/robot.dbc)
set(user_dbc ${CMAKE_CURRENT_SOURCE_DIR}/firmware_iface/user_ecu.dbc)
add_custom_command(OUTPUT ${gen}/robot.h ${gen}/robot.c
  COMMAND hil_dbc generate ${robot_dbc} --lang c --out ${gen}
  DEPENDS ${robot_dbc} hil_dbc VERBATIM)
add_custom_command(OUTPUT ${gen}/user_ecu.h ${gen}/user_ecu.c
  COMMAND hil_dbc generate ${user_dbc} --lang c --out ${gen}
  DEPENDS ${user_dbc} hil_dbc VERBATIM)
add_custom_command(OUTPUT ${gen}/user_ecu_messages.hpp ${gen}/user_ecu_messages.cpp
  COMMAND hil_dbc generate ${user_dbc} --lang cpp --out ${gen} --namespace user_ecu
  DEPENDS ${user_dbc} hil_dbc VERBATIM)
add_library(hil_generated_c STATIC ${gen}/robot.c ${gen}/robot.h ${gen}/user_ecu.c ${gen}/user_ecu.h)
set_target_properties(hil_generated_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(hil_generated_c PRIVATE
  -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -ffp-contract=off $<$<BOOL:${HIL_WERROR}>:-Werror>)
target_include_directories(hil_generated_c PUBLIC ${gen})
target_link_libraries(hil_generated_c PUBLIC m)
hil_add_test(hil_codegen_tests
  SOURCES
    firmware_iface/codegen_test.cpp
    firmware_iface/generated_c_test.cpp
    firmware_iface/generated_cpp_test.cpp
    ${gen}/user_ecu_messages.cpp
    ${gen}/user_ecu_messages.hpp
  DEPS hil_generated_c hil::fwif_dbc
  LABELS codegen)
target_compile_definitions(hil_codegen_tests PRIVATE HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME GeneratedCBuildsForCortexM4WithoutDouble
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware_iface/c_cross_build_check.sh ${gen})
set_tests_properties(GeneratedCBuildsForCortexM4WithoutDouble PROPERTIES LABELS "codegen;cross" SKIP_RETURN_CODE 77)

hil_add_test(hil_fault_injection_tests
  SOURCES fault_injection/campaign_test.cpp fault_injection/injector_test.cpp
  DEPS hil::fault_injection
  LABELS fault_injection)
target_compile_definitions(hil_fault_injection_tests PRIVATE HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

hil_add_test(hil_campaign_tests
  SOURCES bench/campaign_test.cpp bench/campaign_page_test.cpp
  DEPS hil::bench
  LABELS campaign)
target_compile_definitions(hil_campaign_tests PRIVATE HILBENCH="$<TARGET_FILE:hilbench>" HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hil_campaign_tests hilbench)

# hil_dbc check lists what it tolerated with file:line:column; --strict refuses it.
set(HIL_DBC_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/firmware_iface/dbc)
add_test(NAME HilDbcCheckListsTolerations COMMAND hil_dbc check ${HIL_DBC_CORPUS}/missing_semicolon.dbc)
set_tests_properties(HilDbcCheckListsTolerations PROPERTIES LABELS firmware_iface
  PASS_REGULAR_EXPRESSION "missing_semicolon.dbc:9:1: CM_ statement without its closing ';'.*\\[missing-semicolon\\].*2 tolerated irregularities")
add_test(NAME HilDbcStrictRefusesTolerations COMMAND hil_dbc check --strict ${HIL_DBC_CORPUS}/missing_semicolon.dbc)
set_tests_properties(HilDbcStrictRefusesTolerations PROPERTIES LABELS firmware_iface WILL_FAIL TRUE)
add_test(NAME HilDbcStrictNamesTheFirstToleration COMMAND hil_dbc check --strict ${HIL_DBC_CORPUS}/missing_semicolon.dbc)
set_tests_properties(HilDbcStrictNamesTheFirstToleration PROPERTIES LABELS firmware_iface
  PASS_REGULAR_EXPRESSION "missing_semicolon.dbc:9:1: .*missing-semicolon; an error with --strict")

add_test(NAME ArchitectureDependenciesPointOneWay
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture_check.sh ${PROJECT_SOURCE_DIR} ${HIL_GENERATED_DIR})
set_tests_properties(ArchitectureDependenciesPointOneWay PROPERTIES LABELS architecture)

# Real tools, not this project's code, read what the bench writes (label: external).
set(HIL_EXT ${CMAKE_CURRENT_SOURCE_DIR}/external)
set(HIL_EXT_OUT ${CMAKE_CURRENT_BINARY_DIR}/external)
add_test(NAME ExternalSampleFramesAreWritten
  COMMAND hil_dbc synth --out ${HIL_EXT_OUT} --count 3000 --seed 5)
set_tests_properties(ExternalSampleFramesAreWritten PROPERTIES FIXTURES_SETUP external_frames LABELS external)
function(hil_external_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED external_frames LABELS external
                       SKIP_RETURN_CODE 77 TIMEOUT 120)
endfunction()
hil_external_test(PythonCanReadsTheCandumpLog
  /usr/bin/python3 ${HIL_EXT}/check_python_can_log.py ${HIL_EXT_OUT}/frames.log ${HIL_EXT_OUT}/frames.jsonl)
hil_external_test(TsharkDecodesThePcapng
  ${HIL_EXT}/check_tshark.sh ${HIL_EXT_OUT}/frames.pcapng ${HIL_EXT_OUT}/frames.jsonl)
hil_external_test(PythonCanReadsTheAscAsWrittenAndLog2ascWritesItsLines
  /usr/bin/python3 ${HIL_EXT}/check_asc.py ${HIL_EXT_OUT}/frames.asc ${HIL_EXT_OUT}/frames.jsonl ${HIL_EXT_OUT}/frames.wall.log)
hil_external_test(CanUtilsLog2ascConvertsTheLog
  /usr/bin/python3 ${HIL_EXT}/check_log2asc.py ${HIL_EXT_OUT}/frames.wall.log ${HIL_EXT_OUT}/frames.jsonl)
hil_external_test(McapCoreReadsARecordedRunAsItsCsvFrameLogAndReport
  ${HIL_EXT}/check_mcap.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})
hil_external_test(CandiedDecodesLikeTheCodec
  node ${HIL_EXT}/check_candied.mjs ${PROJECT_SOURCE_DIR}/firmware_iface/robot.dbc ${HIL_EXT_OUT}/frames.jsonl)
hil_external_test(CandiedDecodesTheDbcCorpusLikeTheCodec
  node ${HIL_EXT}/check_candied.mjs --corpus ${CMAKE_CURRENT_SOURCE_DIR}/firmware_iface/dbc $<TARGET_FILE:hil_dbc>)
hil_external_test(PythonCanSlcanExchangesFramesBothWays
  ${HIL_EXT}/check_python_can_slcan.sh $<TARGET_FILE:hil_link_echo>)
hil_external_test(Pynmea2ParsesTheGnssNmeaTheBenchWritesOnASerialPort
  ${HIL_EXT}/check_nmea_pynmea2.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})
hil_external_test(Pynmea2SeesTheGnssGarbageFixLossAndDropoutInTheNmea
  ${HIL_EXT}/check_nmea_pynmea2.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR} faults)
hil_external_test(GpsdReportsEveryGnssFixTheBenchWritesAsNmea
  ${HIL_EXT}/check_nmea_gpsd.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})

hil_add_test(hil_firmware_tests
  SOURCES
    firmware/angles_test.cpp
    firmware/axis_kalman_test.cpp
    firmware/ball_map_test.cpp
    firmware/firmware_test.cpp
    firmware/heading_filter_test.cpp
    firmware/mission_test.cpp
    firmware/nn_pid_test.cpp
    firmware/planners_test.cpp
    firmware/pose_estimator_test.cpp
    firmware/track_monitor_test.cpp
  DEPS hil::firmware_core
  LABELS firmware)

hil_add_test(hil_bench_tests
  SOURCES bench/checks_test.cpp bench/closed_loop_test.cpp bench/delivery_test.cpp bench/estimator_test.cpp bench/hostile_firmware_test.cpp
          bench/map_check_test.cpp
          bench/nmea_test.cpp bench/oracle_checks_test.cpp bench/realtime_test.cpp bench/recheck_test.cpp bench/recording_test.cpp bench/run_report_test.cpp bench/run_test.cpp
          bench/scenario_test.cpp
  DEPS hil::bench hil::firmware_link
  LABELS bench)
hil_add_program(hil_scripted_firmware SOURCES bench/scripted_firmware.cpp DEPS hil::firmware_link CLI11::CLI11)
target_compile_definitions(hil_bench_tests PRIVATE HIL_FW_HOST="$<TARGET_FILE:hil_fw_host>"
  HIL_SCRIPTED_FIRMWARE="$<TARGET_FILE:hil_scripted_firmware>" HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(hil_bench_tests hil_fw_host hil_scripted_firmware)

hil_add_test(hil_firmware_crosscheck_tests
  SOURCES firmware/messages_test.cpp firmware/config_test.cpp firmware/stereo_locator_test.cpp firmware/local_frame_test.cpp
  DEPS hil::firmware_core hil::firmware_iface hil::firmware_link hil::sensors
  LABELS firmware)

add_test(NAME FirmwareCoreBuildsForCortexM4WithoutHeapExceptionsOrDouble
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/cross_build_check.sh ${PROJECT_SOURCE_DIR} ${HIL_GENERATED_DIR})
set_tests_properties(FirmwareCoreBuildsForCortexM4WithoutHeapExceptionsOrDouble PROPERTIES LABELS "firmware;cross" SKIP_RETURN_CODE 77)
# The same core linked into an STM32F4 ELF (firmware/targets/stm32f4) and run under QEMU.
add_test(NAME Stm32f4SelfTestPassesUnderQemuTwiceWithTheSameFigures
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/stm32f4_self_test.sh ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_self_test.elf
          ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_fault_test.elf)
set_tests_properties(Stm32f4SelfTestPassesUnderQemuTwiceWithTheSameFigures PROPERTIES LABELS "firmware;cross;qemu" SKIP_RETURN_CODE 77 TIMEOUT 150)
# The STM32F4 firmware ELF driven by the bench under QEMU sends what the in-process one does,
# in either framing of its USART; twice alike, its own cycle counts included.
add_test(NAME QemuFirmwareSendsTheFramesOfTheInProcessFirmwareTwiceAlikeOverCobs
  COMMAND env REPEAT=1 ${CMAKE_CURRENT_SOURCE_DIR}/firmware/qemu_smoke.sh $<TARGET_FILE:hilbench>
          ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_firmware.elf ${PROJECT_SOURCE_DIR}/bench/scenarios/smoke.yaml cobs "5 s")
add_test(NAME QemuFirmwareSendsTheFramesOfTheInProcessFirmwareOverSlcan
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/qemu_smoke.sh $<TARGET_FILE:hilbench>
          ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_firmware.elf ${PROJECT_SOURCE_DIR}/bench/scenarios/smoke.yaml slcan "5 s")
set_tests_properties(QemuFirmwareSendsTheFramesOfTheInProcessFirmwareTwiceAlikeOverCobs
                     QemuFirmwareSendsTheFramesOfTheInProcessFirmwareOverSlcan
                     PROPERTIES LABELS "bench;qemu" SKIP_RETURN_CODE 77 TIMEOUT 300)
# A guest fault ends the run as crash, with the fault registers in the reason.
add_test(NAME QemuGuestFaultEndsTheRunAsCrashWithItsFaultRegisters
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/qemu_fault_run.sh $<TARGET_FILE:hilbench>
          ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_fault_test.elf ${PROJECT_SOURCE_DIR}/bench/scenarios/smoke.yaml)
set_tests_properties(QemuGuestFaultEndsTheRunAsCrashWithItsFaultRegisters PROPERTIES LABELS "bench;qemu" SKIP_RETURN_CODE 77 TIMEOUT 120)
# Ctrl-C in mid-run: the verdict error, and no QEMU left behind.
add_test(NAME QemuIsStoppedWhenTheRunIsInterrupted
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/firmware/qemu_interrupt.sh $<TARGET_FILE:hilbench>
          ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_firmware.elf ${PROJECT_SOURCE_DIR}/bench/scenarios/smoke.yaml)
set_tests_properties(QemuIsStoppedWhenTheRunIsInterrupted PROPERTIES LABELS "bench;qemu" SKIP_RETURN_CODE 77 TIMEOUT 120)
# The whole of paper_16_balls.yaml under QEMU (minutes): registered with
# -DHIL_QEMU_LONG=ON, which .ci/run's last stage sets (label qemu_long).
option(HIL_QEMU_LONG "Register the whole paper_16_balls.yaml run under QEMU as a ctest (label qemu_long)" OFF)
if(HIL_QEMU_LONG)
  add_test(NAME QemuFirmwarePassesPaper16BallsWithTheFramesOfTheInProcessFirmware
    COMMAND env REQUIRE_PASS=1 ${CMAKE_CURRENT_SOURCE_DIR}/firmware/qemu_smoke.sh $<TARGET_FILE:hilbench>
            ${PROJECT_BINARY_DIR}/stm32f4/hil_stm32f4_firmware.elf ${PROJECT_SOURCE_DIR}/bench/scenarios/paper_16_balls.yaml cobs)
  set_tests_properties(QemuFirmwarePassesPaper16BallsWithTheFramesOfTheInProcessFirmware PROPERTIES
    LABELS "qemu_long" SKIP_RETURN_CODE 77 TIMEOUT 1500)
endif()

# docs/scenario.md's key tables are the describe() lists' (tools/hil_config_doc --write updates them).
add_test(NAME ScenarioDocKeyTablesMatchTheDescribeLists
  COMMAND hil_config_doc --check ${PROJECT_SOURCE_DIR}/docs/scenario.md)
set_tests_properties(ScenarioDocKeyTablesMatchTheDescribeLists PROPERTIES LABELS "bench;docs")
# RELIABILITY.md lists, by category, every test of a fault or a bad input there is (issue 17).
add_test(NAME ReliabilityDocListsEveryCaseTheTestsHave
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/reliability.py --check ${PROJECT_SOURCE_DIR}/RELIABILITY.md
          --build ${PROJECT_BINARY_DIR})
set_tests_properties(ReliabilityDocListsEveryCaseTheTestsHave PROPERTIES LABELS docs)
add_test(NAME ReadmeScenarioExamplePassesAndItsTypoGivesTheQuotedMessage
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples_test.py $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})
set_tests_properties(ReadmeScenarioExamplePassesAndItsTypoGivesTheQuotedMessage PROPERTIES LABELS docs)

add_test(NAME AFullDiskOrAReadOnlyOutEndsTheRunWithAClearErrorAndNoHalfWrittenReport
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/full_disk.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})
set_tests_properties(AFullDiskOrAReadOnlyOutEndsTheRunWithAClearErrorAndNoHalfWrittenReport PROPERTIES
  LABELS bench SKIP_RETURN_CODE 77)

add_test(NAME ACampaignInterruptedWhileItsWorkersWaitForTheirFirmwareLeavesNothingBehind
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/campaign_interrupt.sh $<TARGET_FILE:hilbench>)
set_tests_properties(ACampaignInterruptedWhileItsWorkersWaitForTheirFirmwareLeavesNothingBehind PROPERTIES LABELS campaign TIMEOUT 60)

add_test(NAME HilbenchCommandLineReportsAndExitStatuses
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/cli_test.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:hil_scripted_firmware>)
add_test(NAME EveryCommandLineOptionGivenABadValueExitsTwoNamingIt
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/cli_options_test.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})
set_tests_properties(HilbenchCommandLineReportsAndExitStatuses EveryCommandLineOptionGivenABadValueExitsTwoNamingIt
  PROPERTIES LABELS bench)

# Real time (issue 16): smoke.yaml on the wall clock against hil_fw_host --free-running over
# unix:// and a pty with SLCAN, and a stalled bench giving inconclusive timing checks. Serial:
# it measures timing, so it runs with the machine to itself (about 5 minutes).
add_test(NAME RealtimeRunsAgainstAFreeRunningFirmwarePassAndAStalledBenchIsInconclusive
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/realtime/check_realtime.sh $<TARGET_FILE:hilbench> $<TARGET_FILE:hil_fw_host>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(RealtimeRunsAgainstAFreeRunningFirmwarePassAndAStalledBenchIsInconclusive PROPERTIES
  LABELS "bench;realtime" RUN_SERIAL TRUE TIMEOUT 900)

# Every shipped scenario and the mutation suite's own, seeds 1-10, with the reference firmware
# (about a minute on 2 cores): the checks' budgets must hold for the firmware they were set from.
add_test(NAME ReferenceFirmwarePassesEveryScenarioForSeeds1To10
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/reference_sweep.sh $<TARGET_FILE:hilbench> ${PROJECT_SOURCE_DIR})
set_tests_properties(ReferenceFirmwarePassesEveryScenarioForSeeds1To10 PROPERTIES LABELS "bench;sweep" TIMEOUT 900)

# SocketCAN, inside a small VM (scripts/vcan-vm): this machine's kernel has no AF_CAN. Exit 77
# (skipped, with the reason) where QEMU or the Debian kernel package cannot be had.
add_test(NAME VcanTransportContractOnSocketCan
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/vcan-vm/vm.sh run env HIL_REQUIRE_SOCKETCAN=1
          $<TARGET_FILE:hil_firmware_iface_tests> --gtest_filter=*socketcan*)
add_test(NAME VcanEndToEndRunMatchesCandump
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/vcan-vm/vm.sh run ${CMAKE_CURRENT_SOURCE_DIR}/vcan/end_to_end.sh ${PROJECT_BINARY_DIR})
set_tests_properties(VcanTransportContractOnSocketCan VcanEndToEndRunMatchesCandump PROPERTIES
  LABELS vcan SKIP_RETURN_CODE 77 TIMEOUT 900 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The emulated VM (TCG) competes with every other test for the two cores; run alone, its candump
# keeps up with the bus (it lost frames beside the mutation suite's build).
set_tests_properties(VcanEndToEndRunMatchesCandump PROPERTIES RUN_SERIAL TRUE)

# The bench's own mutation suite (tests/mutation/, scripts/mutate.sh). By default: every mutant
# still applies to the sources, the unmutated firmware passes the known mutant's scenario, and
# that mutant is caught — one worker build of hil_fw_host under build/mutation (the dependencies
# on the first run, then a file or two). The whole suite takes longer than a developer's ctest
# should; it is registered with -DHIL_MUTATION_SUITE=ON, which .ci/run's second stage sets.
option(HIL_MUTATION_SUITE "Register the whole mutation suite as a ctest (label mutation_suite)" OFF)
set(HIL_MUTATE /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/mutation/mutate.py --bench $<TARGET_FILE:hilbench>)
add_test(NAME MutationListAppliesAndAKnownMutantIsCaught
  COMMAND ${HIL_MUTATE} --only kalman-innovation-sign --min-caught 1 --jobs 1 --build-jobs 2)
set_tests_properties(MutationListAppliesAndAKnownMutantIsCaught PROPERTIES
  LABELS mutation TIMEOUT 900 RESOURCE_LOCK mutation_workers)
if(HIL_MUTATION_SUITE)
  # The floor is the score measured when the list last changed (RESULTS.md); raise it as checks
  # catch more, never lower it to let a weakened check through.
  add_test(NAME MutationSuiteScore COMMAND ${HIL_MUTATE} --jobs 2 --build-jobs 1 --min-caught 34)
  set_tests_properties(MutationSuiteScore PROPERTIES
    LABELS "mutation;mutation_suite" TIMEOUT 3300 RESOURCE_LOCK mutation_workers)
endif()

# Fuzz targets: replayed over their seeds and regression inputs here; fuzzed by scripts/fuzz.sh.
add_subdirectory(fuzz)
