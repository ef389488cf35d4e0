#!/usr/bin/env bash
# Records what the bench does, for refactors that must not change it: every shipped scenario ×
# seeds 1–3, in-process, plus smoke with the host firmware over unix://. Per run it keeps
# frames.log and report.json without what differs by machine, path or build (wall-clock times,
# hashes, file paths, socket names); plus a campaign of every fault mode on smoke with its
# outcomes table. Compare two snapshots with `diff -r A B`: empty means the same behaviour.
#   scripts/behaviour_snapshot.sh OUT_DIR [BUILD_DIR]
set -euo pipefail
out=${1:?usage: behaviour_snapshot.sh OUT_DIR [BUILD_DIR]}
build=${2:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
bench="$build/tools/hilbench"
host="$build/firmware/targets/host/hil_fw_host"
[ -x "$bench" ] || { echo "no $bench: build first" >&2; exit 2; }
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

keep() {  # keep RUN_DIR NAME
  mkdir -p "$out/$2"
  cp "$1/frames.log" "$out/$2/frames.log"
  # Wall-clock and machine-specific fields differ run to run; everything else must not.
  python3 - "$1/report.json" "$out/$2/report.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
def scrub(x):
    if isinstance(x, dict):
        return {k: scrub(v) for k, v in x.items() if k not in ("wall_time_s", "real_time_factor", "hash", "files", "identity")}
    if isinstance(x, list):
        return [scrub(v) for v in x]
    return x
json.dump(scrub(r), open(sys.argv[2], "w"), indent=1, sort_keys=True)
EOF
}

for scenario in "$here"/bench/scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  for seed in 1 2 3; do
    "$bench" run "$scenario" --seed "$seed" --out "$tmp/$name.$seed" --quiet || true
    keep "$tmp/$name.$seed" "$name.seed$seed"
  done
done
"$bench" run "$here/bench/scenarios/smoke.yaml" --firmware "exec:$host" --out "$tmp/smoke.exec" --quiet || true
keep "$tmp/smoke.exec" "smoke.exec"

# Every fault mode at every boundary once, on smoke, as a campaign: its runs and its outcomes.
cat > "$tmp/every_fault.yaml" <<YAML
name: every_fault
scenarios: [$here/bench/scenarios/smoke.yaml]
seeds: [1]
fault_sets:
  - {name: sensors, faults: [{target: gnss, mode: bias, at: 5 s, for: 4 s, magnitude: 2},
       {target: imu, mode: noise, at: 6 s, for: 3 s, magnitude: 0.05}, {target: encoders, mode: slip, at: 4 s, for: 6 s, magnitude: 0.3},
       {target: start_laser, mode: stuck, on: ball_captured, for: 2 s}, {target: end_laser, mode: rate, at: 2 s, for: 10 s, keep_every: 3},
       {target: camera, mode: ghosts, at: 3 s, for: 3 s, magnitude: 2}, {target: camera, mode: misses, at: 8 s, for: 3 s, probability: 0.5}]}
  - {name: gnss, faults: [{target: gnss, mode: jump, at: 5 s, for: 3 s, magnitude: 3}, {target: gnss, mode: fix_loss, at: 10 s, for: 2 s},
       {target: gnss, mode: drift, at: 12 s, for: 5 s, magnitude: 0.2}, {target: imu, mode: garbage, rate_per_s: 0.2, for: 300 ms},
       {target: encoders, mode: intermittent, at: 3 s, for: 4 s, period: 200 ms}, {target: imu, mode: delay, every: 5 s, for: 1 s, delay: 30 ms}]}
  - {name: frames, faults: [{target: to_firmware, mode: drop, at: 2 s, for: 5 s, probability: 0.2},
       {target: to_firmware, mode: duplicate, at: 4 s, for: 4 s, probability: 0.2}, {target: to_firmware, mode: reorder, at: 6 s, for: 4 s, probability: 0.3},
       {target: from_firmware, mode: delay, at: 3 s, for: 2 s, delay: 20 ms}, {target: from_firmware, mode: corrupt, at: 9 s, for: 2 s, probability: 0.1},
       {target: to_firmware, mode: bus_off, at: 12 s, for: 200 ms}, {target: to_firmware, mode: delay, at: 14 s, for: 1 s, delay: 15 ms, frame_id: 0x100}]}
  - {name: actuators, faults: [{target: left_wheel, mode: weaken, at: 3 s, for: 5 s, magnitude: 0.5},
       {target: right_wheel, mode: stall, at: 9 s, for: 300 ms}, {target: collector, mode: jam, at: 5 s, for: 2 s},
       {target: serve, mode: jam, on: serve_start, for: 1 s}, {target: firmware, mode: reset, at: 20 s, for: 1 s}]}
YAML
"$bench" campaign "$tmp/every_fault.yaml" --jobs 2 --quiet --out "$tmp/campaign" > /dev/null || true
for run in "$tmp"/campaign/runs/*; do keep "$run" "every_fault.$(basename "$run")"; done
sqlite3 "$tmp/campaign/campaign.db" "SELECT id, verdict, outcome, failed_checks, metrics FROM runs ORDER BY id" > "$out/every_fault.table"
echo "snapshot in $out"
