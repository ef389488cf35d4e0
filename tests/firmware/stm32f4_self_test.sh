#!/usr/bin/env bash
# The firmware self-test ELF (firmware/targets/stm32f4/self_test.cpp) under QEMU's netduinoplus2:
# the reference firmware core on the Cortex-M4F, exiting QEMU through semihosting with its
# verdict. One emulated instruction costs 8 ns (-icount shift=3), so the cycle counts it prints
# are the same run to run; the run is checked twice for that. FAULT_ELF, built to fault, must end
# with the fault registers on the console and exit status 3. Exit 77 (skip) without QEMU or ELFs.
set -u
elf=${1:?usage: stm32f4_self_test.sh SELF_TEST_ELF FAULT_ELF}
fault_elf=${2:?usage: stm32f4_self_test.sh SELF_TEST_ELF FAULT_ELF}
if ! command -v qemu-system-arm >/dev/null 2>&1; then
  echo "SKIP: qemu-system-arm not found (Debian: apt-get install qemu-system-arm; scripts/setup.sh does)"
  exit 77
fi
if [ ! -f "$elf" ]; then
  echo "SKIP: $elf not built (arm-none-eabi-g++ missing when the build was configured)"
  exit 77
fi
run() {
  timeout 60 qemu-system-arm -M netduinoplus2 -nographic -monitor none -serial null \
    -semihosting-config enable=on,target=native -icount shift=3,align=off,sleep=off -kernel "$1" 2>&1
}  # semihosting's console is QEMU's stderr
first=$(run "$elf"); status=$?
echo "$first"
[ $status -eq 124 ] && { echo "FAIL: QEMU ran past 60 s"; exit 1; }
[ $status -eq 0 ] || { echo "FAIL: the self-test exited with status $status"; exit 1; }
echo "$first" | grep -q "^self-test passed" || { echo "FAIL: exit status 0 without the self-test's verdict"; exit 1; }
second=$(run "$elf")
[ "$first" = "$second" ] || { echo "FAIL: a second run printed other figures:"; echo "$second"; exit 1; }
echo "the same figures in a second run"
fault=$(run "$fault_elf"); status=$?
echo "$fault"
[ $status -eq 3 ] || { echo "FAIL: the faulting firmware exited with status $status, not 3"; exit 1; }
echo "$fault" | grep -q "^FAULT: CFSR 0x" || { echo "FAIL: no fault registers reported"; exit 1; }
echo "the faulting firmware reported its fault registers and exited 3"
