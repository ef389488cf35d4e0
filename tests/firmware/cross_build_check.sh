#!/usr/bin/env bash
# Builds firmware/core for the STM32F407's Cortex-M4F (hard float, single-precision FPU) with
# -Werror and checks what the objects need from outside: no heap (malloc/new), no exceptions or
# RTTI machinery, no double-precision arithmetic (software-emulated on this FPU); and that the
# firmware object fits the chip's RAM. GENERATED_DIR holds the message code generated from
# robot.dbc at build time (firmware/core/robot_messages.*). Exit 77 (skip) without the cross compiler.
set -u
root=${1:?usage: cross_build_check.sh REPO_ROOT GENERATED_DIR}
gen=${2:?usage: cross_build_check.sh REPO_ROOT GENERATED_DIR}
cxx=${HIL_ARM_CXX:-arm-none-eabi-g++}
if ! command -v "$cxx" >/dev/null 2>&1; then
  echo "SKIP: $cxx not found (Debian: apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib)"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
flags=(-std=c++20 -O2 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -fno-exceptions -fno-rtti
       -ffp-contract=off -Wall -Wextra -Wconversion -Wshadow -Wdouble-promotion -Werror -I"$root" -I"$gen")
status=0
for src in "$root"/firmware/core/*.cpp "$gen"/firmware/core/*.cpp; do
  "$cxx" "${flags[@]}" -c "$src" -o "$out/$(basename "$src").o" || { echo "FAIL: $src does not build"; status=1; }
done
[ $status -eq 0 ] || exit 1
# 192 KB of SRAM on the STM32F407 (128 KB main + 64 KB CCM); the firmware must leave room for stacks.
cat > "$out/ram.cpp" <<'CPP'
#include "firmware/core/firmware.hpp"
static_assert(sizeof(fw::Firmware) < 64 * 1024, "fw::Firmware no longer fits the RAM budget");
extern const unsigned kFirmwareBytes = sizeof(fw::Firmware);
CPP
"$cxx" "${flags[@]}" -c "$out/ram.cpp" -o "$out/ram.o" || { echo "FAIL: RAM budget"; exit 1; }
forbidden='^(malloc|calloc|realloc|free|_Zn[wa]|_Zd[la]|__cxa_|_Unwind_|__gxx_personality|__aeabi_d|__aeabi_[fil]2d|__aeabi_ul2d|__aeabi_l2d|_ZTI|_ZTS|__dynamic_cast)'
needs=$(arm-none-eabi-nm -u "$out"/*.o | awk 'NF==2 {print $2}' | sort -u)
bad=$(echo "$needs" | grep -E "$forbidden" || true)
if [ -n "$bad" ]; then
  echo "FAIL: firmware/core needs heap, exceptions, RTTI or double precision:"
  echo "$bad"
  exit 1
fi
text=$(arm-none-eabi-size -t "$out"/*.o | tail -1 | awk '{print $1}')
arm-none-eabi-objcopy -O binary -j .rodata "$out/ram.o" "$out/ram.bin"
ram=$(od -An -tu4 "$out/ram.bin" | awk '{print $1}')
echo "firmware/core for Cortex-M4F: $(ls "$out"/*.cpp.o 2>/dev/null | wc -l) objects, ${text} bytes of code, fw::Firmware ${ram} bytes of RAM; no heap, exceptions, RTTI or double"
