#!/usr/bin/env bash
# The STM32F4 firmware ELF under QEMU, driven by the bench: `hilbench run --firmware qemu:ELF`,
# SLCAN on the emulated USART1, against the in-process reference firmware on the same scenario.
# Its frames.log less LOOP_TIMING (the firmware's own cycle counts on the emulated core) must be
# byte-identical to the in-process one's: the same core, built for the Cortex-M4F with newlib's
# libm, decides the same. Every check but loop_time must agree; loop_time must report real
# (non-zero) loop times. Exit 77 (skip) without QEMU or the ELF.
# usage: qemu_smoke.sh HILBENCH FIRMWARE_ELF SCENARIO [DURATION, e.g. "5 s"]
set -u
bench=${1:?usage: qemu_smoke.sh HILBENCH FIRMWARE_ELF SCENARIO [DURATION]}
elf=${2:?usage: qemu_smoke.sh HILBENCH FIRMWARE_ELF SCENARIO [DURATION]}
scenario=${3:?usage: qemu_smoke.sh HILBENCH FIRMWARE_ELF SCENARIO [DURATION]}
duration=()
[ $# -ge 4 ] && duration=(--duration "$4")
command -v qemu-system-arm >/dev/null 2>&1 || { echo "SKIP: qemu-system-arm not found (scripts/setup.sh installs it)"; exit 77; }
[ -f "$elf" ] || { echo "SKIP: $elf not built (arm-none-eabi-g++ missing when the build was configured)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bench" run "$scenario" "${duration[@]}" --quiet --out "$work/inproc"
start=$(date +%s.%N)
"$bench" run "$scenario" "${duration[@]}" --quiet --out "$work/qemu" --firmware "qemu:$elf"
end=$(date +%s.%N)
python3 - "$work" "$start" "$end" <<'PY'
import json, sys
work = sys.argv[1]
wall = float(sys.argv[3]) - float(sys.argv[2])
ref, r = (json.load(open(f"{work}/{run}/report.json")) for run in ("inproc", "qemu"))
assert r["verdict"] in ("pass", "fail"), f"verdict {r['verdict']}: {r['reason']}"
assert r["sim_time_s"] == ref["sim_time_s"], f"reached {r['sim_time_s']} s, in-process {ref['sim_time_s']} s"
assert "qemu-system-arm" in r["firmware"]["identity"], r["firmware"]
def frames(run):
    return [l for l in open(f"{work}/{run}/frames.log") if " 320#" not in l]
a, b = frames("inproc"), frames("qemu")
assert len(a) > 1000, f"only {len(a)} frames"
if a != b:
    i = next(i for i, (x, y) in enumerate(zip(a + [None], b + [None])) if x != y)
    sys.exit(f"frames differ at line {i}: in-process {a[i] if i < len(a) else None!r}, QEMU {b[i] if i < len(b) else None!r}")
verdicts = lambda rep: {c["name"]: c["passed"] for c in rep["checks"] if c["name"] != "loop_time"}
assert verdicts(r) == verdicts(ref), f"checks differ: QEMU {verdicts(r)}, in-process {verdicts(ref)}"
loop = next(c for c in r["checks"] if c["name"] == "loop_time")
assert r["metrics"]["loop_time.max_us"] > 0, f"loop_time judged nothing: {loop['summary']}"
print(f"QEMU: {r['sim_time_s']:.1f} s of {r['scenario']['name']} in {wall:.1f} s wall ({r['sim_time_s'] / wall:.2f}x), "
      f"{r['lockstep_stops']} stops, {r['lockstep']['delivery']}; {len(b)} frames identical to the in-process run's "
      f"less LOOP_TIMING; every other check agrees; loop_time {'ok' if loop['passed'] else 'FAIL'}: {loop['summary']}")
PY
