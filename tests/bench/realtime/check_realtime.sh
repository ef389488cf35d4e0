#!/bin/bash
# The bench in real time (issue 16): smoke.yaml against hil_fw_host --free-running as the
# device under test, over unix:// and over a pty speaking SLCAN, fails no check, with the
# bench's own lateness and the measured latency in the report (a timing check passes, or is
# inconclusive where the bench itself was late, and says so); with an artificial 100 ms stall of the bench
# (the test-only --test-bench-stall), the timing checks it spoils say inconclusive, never
# failed, and the verdict is inconclusive (exit 4, junit skipped), and so it is when its logs
# are judged again offline (hilbench check --log); and hil_fw_host as a board
# already running on a serial line (a socat pty pair) that the bench only opens.
# Usage: check_realtime.sh HILBENCH HIL_FW_HOST SOURCE_DIR
set -u
bench=$1 fw=$2 src=$3
scenario=$src/tests/bench/realtime/realtime_smoke.yaml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

run() {  # NAME EXPECTED_EXITS (comma-separated) FIRMWARE ARGS...
  local name=$1 expected=$2 firmware=$3
  shift 3
  timeout 300 "$bench" run "$scenario" --firmware "$firmware" --out "$out/$name" -q "$@"
  local rc=$?
  [[ ",$expected," == *",$rc,"* ]] || fail "$name: exit $rc, expected $expected"
  /usr/bin/python3 - "$out/$name" "$name" <<'PY' || fail "$name: report"
import json, sys
d, name = sys.argv[1], sys.argv[2]
r = json.load(open(d + "/report.json"))
status = {c["name"]: c["status"] for c in r["checks"]}
b = r["bench_timing"]
print(f"{name}: {r['verdict']} ({r['reason']}); bench lateness p50 {b['step_lateness_us']['p50']:.0f} / "
      f"p99 {b['step_lateness_us']['p99']:.0f} / max {b['step_lateness_us']['max']:.0f} us, "
      f"{b['late_steps']} late steps, {b['missed_deadlines']} missed; {b['scheduling']}; "
      f"latency p99 {r['metrics']['latency.p99_ms']:.2f} ms; {r['link']['url']}")
for c in r["checks"]:  # what did not pass, for the log
    if c["status"] != "passed":
        print(f"  {c['status']:12} {c['name']}: {c['summary'][:200]}")
        for e in c["evidence"][:3]:
            print(f"      {e['t_s']:.3f} s: {e['what'][:200]}")
assert r["timing"] == "realtime"
assert b["steps"] >= r["sim_time_s"] * 1000 - 1 and r["sim_time_s"] > 30, (b["steps"], r["sim_time_s"])  # a step per ms
assert r["metrics"]["latency.p50_ms"] > 0  # measured on the wall clock, not 0 as in lockstep
if name == "stall":
    assert b["step_lateness_us"]["max"] >= 100000, b  # the stall is in the bench's own record
    for check in ("cycles", "latency"):
        assert status[check] == "inconclusive", (check, status[check])
    assert "failed" not in status.values(), status
    junit = open(d + "/junit.xml").read()
    assert 'skipped="2"' in junit and "<skipped message=\"inconclusive" in junit, junit[:400]
else:
    # This shared VM sometimes holds the bench back for milliseconds even under SCHED_FIFO
    # (measured up to 35 ms): the timing checks measured across it are inconclusive, and the
    # record shows why. No check may fail.
    timing = {"cycles", "latency", "commands", "loop_time"}
    assert all(status[c] != "failed" for c in timing), status
    if "inconclusive" in status.values():
        assert b["late_steps"] > 0, b
        assert {c for c, s in status.items() if s == "inconclusive"} <= {"cycles", "latency"}, status
    assert "failed" not in status.values(), status  # the mission, the map, the storage: as in lockstep
PY
}

host="exec:$fw --free-running"
run unix 0,4 "$host"
run slcan_pty 0,4 "$host" --link slcan://pty
run stall 4 "$host" --test-bench-stall "30 s+100 ms"

# The stalled run judged again offline from its logs (frames.log + truth.bin, with the bench's
# late spans): inconclusive again, each check's status and figures as in the run.
"$bench" check "$scenario" --log "$out/stall/frames.log" --out "$out/stall_again" -q; rc=$?
[ $rc -eq 4 ] || fail "stall, rechecked offline: exit $rc, expected 4"
/usr/bin/python3 - "$out/stall/report.json" "$out/stall_again/report.json" <<'PY' || fail "stall, rechecked offline: report"
import json, sys
run, again = (json.load(open(f)) for f in sys.argv[1:])
assert again["verdict"] == run["verdict"] == "inconclusive", (run["verdict"], again["verdict"])
for a, b in zip(run["checks"], again["checks"]):  # evidence may name a late span's final extent
    assert (a["name"], a["status"], a["metrics"]) == (b["name"], b["status"], b["metrics"]), (a["name"], a["status"], b["status"])
print("stall, rechecked offline:", again["verdict"], "-", again["reason"])
PY

# A board: a device already running on a serial line the bench only opens (firmware: board).
# hil_fw_host is that device on one end of a socat pty pair, the bench on the other.
. "$src/tests/external/pty_pair.sh"
pty_pair "$out" bench_end board_end
"$fw" "slcan://$out/board_end?role=device" --free-running 2>"$out/board.log" &
board=$!
run board 0,4 board --link "slcan://$out/bench_end"
kill "$board" "$socat_pid" 2>/dev/null
[ "$failures" -eq 0 ] && echo "real time: 4 runs as expected"
exit $((failures > 0))
