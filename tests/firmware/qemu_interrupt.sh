#!/usr/bin/env bash
# Ctrl-C stops QEMU: `hilbench run --firmware qemu:ELF` interrupted (SIGINT) in mid-run ends with
# the verdict error ("interrupted"), its reports written, and leaves no qemu-system-arm behind.
# Exit 77 (skip) without QEMU or the ELF.
# usage: qemu_interrupt.sh HILBENCH FIRMWARE_ELF SCENARIO
set -u
bench=${1:?usage: qemu_interrupt.sh HILBENCH FIRMWARE_ELF SCENARIO}
elf=${2:?usage: qemu_interrupt.sh HILBENCH FIRMWARE_ELF SCENARIO}
scenario=${3:?usage: qemu_interrupt.sh HILBENCH FIRMWARE_ELF SCENARIO}
. "$(dirname "$0")/qemu_common.sh"
require_qemu_and "$elf"
"$bench" run "$scenario" --quiet --out "$work" --firmware "qemu:$elf" &
pid=$!
for _ in $(seq 100); do  # until QEMU runs under it (10 s at most)
  qemu=$(pgrep -P "$pid" -f qemu-system-arm | head -1)
  [ -n "$qemu" ] && break
  sleep 0.1
done
[ -n "${qemu:-}" ] || { echo "FAIL: no QEMU under hilbench within 10 s"; kill -9 "$pid"; exit 1; }
sleep 2
kill -INT "$pid"
for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && { echo "FAIL: hilbench still running 10 s after SIGINT"; kill -9 "$pid"; exit 1; }
wait "$pid"
echo "hilbench exited with status $? after SIGINT"
kill -0 "$qemu" 2>/dev/null && { echo "FAIL: QEMU (pid $qemu) outlived the run"; kill -9 "$qemu"; exit 1; }
python3 - "$work/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"verdict {r['verdict']}: {r['reason']}")
assert r["verdict"] == "error" and "interrupted" in r["reason"], r["reason"]
PY
