#!/usr/bin/env bash
# Fails when an include points against DESIGN.md's dependency direction:
# bench -> {fault_injection, plant, firmware_iface} -> common, firmware/core -> nothing, and
# the STM32F4 target -> firmware/core only.
# GENERATED_DIR (optional): the code the build generated from robot.dbc, held to the same rules.
set -u
root=${1:-.}
generated=${2:-}
cd "$root" || exit 2
status=0
forbid() {  # forbid MODULE_DIR PATTERN...
  local dir=$1; shift
  [ -d "$dir" ] || return 0
  for pat in "$@"; do
    if hits=$(grep -rnE "#include \"($pat)/" "$dir" --include='*.hpp' --include='*.cpp' --include='*.h'); then
      echo "$dir must not include $pat/:"; echo "$hits"; status=1
    fi
  done
}
forbid common plant firmware_iface fault_injection bench firmware
forbid plant firmware_iface fault_injection bench firmware
forbid firmware_iface plant fault_injection bench firmware
forbid fault_injection bench firmware
forbid firmware/core common plant firmware_iface fault_injection bench
forbid firmware/targets/stm32f4 common plant firmware_iface fault_injection bench
if [ -n "$generated" ]; then
  forbid "$generated/firmware_iface" plant fault_injection bench firmware
  forbid "$generated/firmware/core" common plant firmware_iface fault_injection bench
fi
[ $status -eq 0 ] && echo "architecture: includes point one way"
exit $status
