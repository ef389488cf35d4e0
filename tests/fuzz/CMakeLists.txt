# Fuzz targets (issue 17): one source per input the bench or the firmware reads from outside.
# Normal build: each becomes hil_fuzz_NAME, a replay program run by ctest over its seeds and
# its regression inputs (regressions/NAME/). With -DHIL_FUZZ=ON under clang (scripts/fuzz.sh)
# each becomes a libFuzzer binary instead, with ASan and UBSan, and nothing else is built.
set(HIL_FUZZ_TARGETS dbc codec slcan cobs kernel_frame candump signal_map scenario campaign firmware_frames)
set(fuzz_deps_dbc hil::firmware_iface)
set(fuzz_deps_codec hil::firmware_iface)
set(fuzz_deps_slcan hil::firmware_iface hil::firmware_core)
set(fuzz_deps_cobs hil::firmware_iface hil::firmware_core)
set(fuzz_deps_kernel_frame hil::firmware_iface)
set(fuzz_deps_candump hil::firmware_iface)
set(fuzz_deps_signal_map hil::firmware_iface)
set(fuzz_deps_scenario hil::bench)
set(fuzz_deps_campaign hil::fault_injection)
set(fuzz_deps_firmware_frames hil::firmware_core)
# The STM32F4 target's link codecs are board-free: compiled in for the two serial framings.
set(fuzz_extra_slcan ${PROJECT_SOURCE_DIR}/firmware/targets/stm32f4/link_codecs.cpp)
set(fuzz_extra_cobs ${PROJECT_SOURCE_DIR}/firmware/targets/stm32f4/link_codecs.cpp)

foreach(name IN LISTS HIL_FUZZ_TARGETS)
  set(sources ${name}_fuzz.cpp fuzz_support.cpp ${fuzz_extra_${name}})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(HIL_FUZZ)
    hil_add_program(hil_fuzz_${name} SOURCES ${sources} DEPS ${fuzz_deps_${name}})
    target_compile_definitions(hil_fuzz_${name} PRIVATE HIL_LIBFUZZER)
    target_link_options(hil_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # The same replay under the sanitizers (an input that was undefined behaviour only shows
    # here): libFuzzer runs the seeds, written out first, and the regressions once (-runs=0).
    set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
    if(NOT EXISTS ${regressions})
      set(regressions "")
    endif()
    add_test(NAME FuzzTarget_${name}_RunsItsSeedsAndEveryRegressionInputWithoutAFinding
      COMMAND sh -c "HIL_FUZZ_SEEDS_OUT=${seeds} \"$0\" && \"$0\" -runs=0 ${seeds} ${regressions}" $<TARGET_FILE:hil_fuzz_${name}>)
  else()
    hil_add_program(hil_fuzz_${name} SOURCES ${sources} fuzz_main.cpp DEPS ${fuzz_deps_${name}})
    add_test(NAME FuzzTarget_${name}_RunsItsSeedsAndEveryRegressionInputWithoutAFinding
      COMMAND hil_fuzz_${name} --regressions ${regressions})
  endif()
  set_tests_properties(FuzzTarget_${name}_RunsItsSeedsAndEveryRegressionInputWithoutAFinding PROPERTIES LABELS fuzz)
  target_compile_definitions(hil_fuzz_${name} PRIVATE HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
if(HIL_FUZZ)
  add_custom_target(fuzz_targets)
  foreach(name IN LISTS HIL_FUZZ_TARGETS)
    add_dependencies(fuzz_targets hil_fuzz_${name})
  endforeach()
endif()
