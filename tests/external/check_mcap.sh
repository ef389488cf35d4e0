#!/usr/bin/env bash
# A run recorded with --record all (smoke_imu_dropout.yaml: an IMU dropout window) is read by the
# MCAP project's reader, npm @mcap/core, and held to its signals.csv, frames.log and report.json
# (check_mcap.mjs); the same run twice, and the run judged again offline from its logs
# (hilbench check --log --record all), give byte-identical signals.csv and run.mcap.
# Usage: check_mcap.sh HILBENCH SOURCE_DIR
set -uo pipefail
bench=$1 src=$2
here=$(cd "$(dirname "$0")" && pwd)
command -v node >/dev/null || { echo "SKIP: node missing (scripts/setup.sh)"; exit 77; }
[ -d "$here/node_modules/@mcap/core" ] || { echo "SKIP: npm @mcap/core missing (scripts/setup.sh runs npm ci in tests/external)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for k in 1 2; do
  "$bench" run "$src/tests/mutation/smoke_imu_dropout.yaml" --record all -q --out "$dir/run$k" || { echo "FAIL: the run failed"; exit 1; }
done
for f in signals.csv run.mcap; do
  cmp -s "$dir/run1/$f" "$dir/run2/$f" || { echo "FAIL: $f differs between two runs of one seed"; exit 1; }
done
# Judged again offline from frames.log and truth.bin, the run records the same signals.
"$bench" check "$src/tests/mutation/smoke_imu_dropout.yaml" --log "$dir/run1/frames.log" --out "$dir/again" --record all -q ||
  { echo "FAIL: the offline re-check failed"; exit 1; }
for f in signals.csv run.mcap; do
  cmp -s "$dir/run1/$f" "$dir/again/$f" || { echo "FAIL: $f recorded offline differs from the run's"; exit 1; }
done
node "$here/check_mcap.mjs" "$dir/run1"
