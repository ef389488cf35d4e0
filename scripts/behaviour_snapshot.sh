#!/usr/bin/env bash
# Records what the bench does, for refactors that must not change it: every shipped scenario ×
# seeds 1–3, in-process, plus smoke with the host firmware over unix://. Per run it keeps
# frames.log and report.json without its wall-clock fields and hashes (the firmware's hash is
# the bench's own executable's when in-process). Compare two snapshots with `diff -r A B` (empty: the same behaviour).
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
        return {k: scrub(v) for k, v in x.items() if k not in ("wall_time_s", "real_time_factor", "hash")}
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
echo "snapshot in $out"
