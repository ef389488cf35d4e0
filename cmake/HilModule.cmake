# Compile settings shared by every hilbench target: warnings, and the floating-point rules that
# keep results bit-identical between runs and machines (no fused multiply-add contraction).
function(hil_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual -Wimplicit-fallthrough
    # g++ 12 warns on designated initialisers that skip members with default initialisers,
    # which is the point of definition structs with defaults.
    -Wno-missing-field-initializers
    -ffp-contract=off)
  if(HIL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# hil_add_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One static library per module folder, aliased hil::NAME. Headers are included by module path
# from the repository root ("plant/plant.hpp"), so an include line names the module it uses.
function(hil_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(hil_${name} STATIC ${ARG_SOURCES})
  add_library(hil::${name} ALIAS hil_${name})
  target_include_directories(hil_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(hil_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  hil_target_defaults(hil_${name})
endfunction()

# hil_add_program(NAME SOURCES ... [DEPS ...]): tools, tests and benchmarks.
function(hil_add_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  hil_target_defaults(${name})
endfunction()
