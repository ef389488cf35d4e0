#!/bin/bash
# The bench's own lateness in real time (issue 16's benchmark): 60 s of smoke.yaml against
# hil_fw_host --free-running over unix://, with the machine idle and with one core kept busy
# (a shell busy loop), each with normal scheduling and with SCHED_FIFO 50 + mlockall where
# permitted. Prints one line per configuration from report.json's bench_timing.
# Usage: perf/realtime_lateness.sh [BUILD_DIR]   (results: BENCHMARKS.md, "Real time")
set -eu
build=${1:-build}
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"; kill $(jobs -p) 2>/dev/null || true' EXIT
for load in idle loaded; do
  busy=""
  if [ "$load" = loaded ]; then
    (while :; do :; done) &
    busy=$!
  fi
  for sched in normal fifo; do
    cat > "$out/$load-$sched.yaml" <<YAML
extends: $src/bench/scenarios/smoke.yaml
timing: realtime
duration: 60 s
realtime: {priority: $([ $sched = fifo ] && echo 50 || echo 0), lock_memory: $([ $sched = fifo ] && echo true || echo false)}
YAML
    "$build/tools/hilbench" run "$out/$load-$sched.yaml" --firmware "exec:$build/firmware/targets/host/hil_fw_host --free-running" \
      --out "$out/$load-$sched" -q || true
    /usr/bin/python3 - "$out/$load-$sched/report.json" "$load" "$sched" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); b = r["bench_timing"]; s = b["step_lateness_us"]; w = b["work_per_step_us"]
print(f"{sys.argv[2]:6} {sys.argv[3]:6}  lateness p50 {s['p50']:5.0f}  p99 {s['p99']:6.0f}  max {s['max']:7.0f} us  "
      f"over 500 us {b['late_steps']:4}  missed {b['missed_deadlines']:4}  work p99 {w['p99']:4.0f} max {w['max']:5.0f} us  "
      f"latency p99 {r['metrics']['latency.p99_ms']:.2f} ms  verdict {r['verdict']}  ({b['scheduling']})")
PY
  done
  [ -n "$busy" ] && kill "$busy"
done
