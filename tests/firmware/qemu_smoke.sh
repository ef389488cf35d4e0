#!/usr/bin/env bash
# The STM32F4 firmware ELF under QEMU, driven by the bench: `hilbench run --firmware qemu:ELF
# --link LINK`, frames on the emulated USART1 in the LINK framing (cobs or slcan,
# docs/link_framing.md), against the in-process reference firmware on the same scenario. Its
# frames.log less LOOP_TIMING and KERNEL_TIMING (the firmware's own cycle counts on the emulated core) must be
# byte-identical to the in-process one's: the same core, built for the Cortex-M4F with newlib's
# libm, decides the same. Every check must agree with the in-process run's but loop_time, which
# must judge real (non-zero) loop times and pass, and report the estimator step's cycles. With
# REPEAT=1 QEMU runs twice and the two frames.log must be byte-identical, the cycle counts
# included (-icount: they repeat). With REQUIRE_PASS=1 the QEMU run's verdict must be pass and
# the NN-PID's cycles reported (a whole run steers).
# Exit 77 (skip) without QEMU or the ELF.
# usage: [REPEAT=1] [REQUIRE_PASS=1] qemu_smoke.sh HILBENCH FIRMWARE_ELF SCENARIO LINK [DURATION, e.g. "5 s"]
set -u
usage="usage: qemu_smoke.sh HILBENCH FIRMWARE_ELF SCENARIO LINK [DURATION]"
bench=${1:?$usage}
elf=${2:?$usage}
scenario=${3:?$usage}
link=${4:?$usage}
duration=()
[ $# -ge 5 ] && duration=(--duration "$5")
. "$(dirname "$0")/qemu_common.sh"
require_qemu_and "$elf"
"$bench" run "$scenario" "${duration[@]}" --quiet --out "$work/inproc"
start=$(date +%s.%N)
"$bench" run "$scenario" "${duration[@]}" --quiet --out "$work/qemu" --firmware "qemu:$elf" --link "$link"
end=$(date +%s.%N)
if [ "${REPEAT:-0}" = 1 ]; then
  "$bench" run "$scenario" "${duration[@]}" --quiet --out "$work/again" --firmware "qemu:$elf" --link "$link"
  cmp "$work/qemu/frames.log" "$work/again/frames.log" || { echo "FAIL: a second QEMU run logged other frames"; exit 1; }
  echo "a second QEMU run: frames.log byte-identical, LOOP_TIMING and KERNEL_TIMING included"
fi
python3 - "$work" "$start" "$end" <<'PY'
import json, os, sys
work = sys.argv[1]
wall = float(sys.argv[3]) - float(sys.argv[2])
ref, r = (json.load(open(f"{work}/{run}/report.json")) for run in ("inproc", "qemu"))
assert r["verdict"] in ("pass", "fail"), f"verdict {r['verdict']}: {r['reason']}"
assert r["sim_time_s"] == ref["sim_time_s"], f"reached {r['sim_time_s']} s, in-process {ref['sim_time_s']} s"
assert "qemu-system-arm" in r["firmware"]["identity"], r["firmware"]
def frames(run):
    return [l for l in open(f"{work}/{run}/frames.log") if " 320#" not in l and " 321#" not in l]
a, b = frames("inproc"), frames("qemu")
assert len(a) > 1000, f"only {len(a)} frames"
if a != b:
    i = next(i for i, (x, y) in enumerate(zip(a + [None], b + [None])) if x != y)
    sys.exit(f"frames differ at line {i}: in-process {a[i] if i < len(a) else None!r}, QEMU {b[i] if i < len(b) else None!r}")
verdicts = lambda rep: {c["name"]: c["passed"] for c in rep["checks"] if c["name"] != "loop_time"}
assert verdicts(r) == verdicts(ref), f"checks differ: QEMU {verdicts(r)}, in-process {verdicts(ref)}"
loop = next(c for c in r["checks"] if c["name"] == "loop_time")
assert r["metrics"]["loop_time.max_us"] > 0, f"loop_time judged nothing: {loop['summary']}"
assert loop["passed"], f"loop_time failed under QEMU: {loop['summary']}"
assert r["metrics"].get("loop_time.estimator_max_cycles", 0) > 0, f"no estimator cycles reported: {loop['summary']}"
if os.environ.get("REQUIRE_PASS") == "1":
    assert r["verdict"] == "pass", f"verdict {r['verdict']}: {r['reason']}"
    assert r["metrics"].get("loop_time.network_max_cycles", 0) > 0, f"no NN-PID cycles reported: {loop['summary']}"
assert r["link"]["protocol_errors"] == 0, f"protocol errors on the USART: {r['link']}"
print(f"QEMU: {r['sim_time_s']:.1f} s of {r['scenario']['name']} in {wall:.1f} s wall ({r['sim_time_s'] / wall:.2f}x), "
      f"{r['lockstep_stops']} stops, {r['lockstep']['delivery']}, {r['link']['url'].split(':')[0]}: "
      f"{r['link']['bytes_sent'] / r['sim_time_s'] / 1000:.1f} KB sent, {r['link']['bytes_received'] / r['sim_time_s'] / 1000:.1f} KB "
      f"received per simulated s; verdict {r['verdict']}; {len(b)} frames identical to the in-process run's "
      f"less LOOP_TIMING and KERNEL_TIMING; every other check agrees; loop_time {'ok' if loop['passed'] else 'FAIL'}: {loop['summary']}")
PY
