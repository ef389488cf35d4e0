#!/usr/bin/env bash
# A guest fault ends a bench run as crash with the fault registers: `hilbench run --firmware
# qemu:FAULT_ELF` on an ELF built to fault (firmware/targets/stm32f4/fault_test.cpp), whose fault
# handler prints CFSR/HFSR/MMFAR/BFAR/ICSR on semihosting and exits QEMU with status 3. The
# report's verdict must be crash, its reason must carry the registers and QEMU's exit status,
# and its firmware identity QEMU's version. Exit 77 (skip) without QEMU or the ELF.
# usage: qemu_fault_run.sh HILBENCH FAULT_ELF SCENARIO
set -u
bench=${1:?usage: qemu_fault_run.sh HILBENCH FAULT_ELF SCENARIO}
elf=${2:?usage: qemu_fault_run.sh HILBENCH FAULT_ELF SCENARIO}
scenario=${3:?usage: qemu_fault_run.sh HILBENCH FAULT_ELF SCENARIO}
. "$(dirname "$0")/qemu_common.sh"
require_qemu_and "$elf"
timeout 60 "$bench" run "$scenario" --quiet --out "$work" --firmware "qemu:$elf"
status=$?
[ $status -eq 124 ] && { echo "FAIL: the run did not end within 60 s"; exit 1; }
python3 - "$work/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"verdict {r['verdict']}: {r['reason']}")
assert r["verdict"] == "crash", r["verdict"]
assert "QEMU exited with status 3: FAULT: CFSR 0x" in r["reason"], r["reason"]
assert "QEMU emulator version" in r["firmware"]["identity"], r["firmware"]["identity"]
PY
