#!/usr/bin/env bash
# Builds the C99 code `hil_dbc generate --lang c` wrote (DIR/*.c) for the STM32F407's Cortex-M4F
# (hard float, single-precision FPU) with -Werror -Wdouble-promotion, and checks what the objects
# need from outside: no double-precision arithmetic (software-emulated on this FPU), no heap.
# Exit 77 (skip) without the cross compiler.
set -u
dir=${1:?usage: c_cross_build_check.sh GENERATED_C_DIR}
cc=${HIL_ARM_CC:-arm-none-eabi-gcc}
if ! command -v "$cc" >/dev/null 2>&1; then
  echo "SKIP: $cc not found (Debian: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
flags=(-std=c99 -O2 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -ffp-contract=off
       -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror -I"$dir")
sources=("$dir"/*.c)
[ -e "${sources[0]}" ] || { echo "FAIL: no generated C in $dir"; exit 1; }
for src in "${sources[@]}"; do
  "$cc" "${flags[@]}" -c "$src" -o "$out/$(basename "$src").o" || { echo "FAIL: $src does not build"; exit 1; }
done
forbidden='^(malloc|calloc|realloc|free|__aeabi_d|__aeabi_[fil]2d|__aeabi_ul2d|__aeabi_l2d)'
bad=$(arm-none-eabi-nm -u "$out"/*.o | awk 'NF==2 {print $2}' | sort -u | grep -E "$forbidden" || true)
if [ -n "$bad" ]; then
  echo "FAIL: the generated C needs heap or double precision:"
  echo "$bad"
  exit 1
fi
text=$(arm-none-eabi-size -t "$out"/*.o | tail -1 | awk '{print $1}')
echo "generated C for Cortex-M4F: ${#sources[@]} sources, ${text} bytes of code; no heap or double"
