#!/bin/bash
# What recording a run costs (issue 18's benchmark): a shipped scenario run N times with each
# --record setting (none, csv, mcap, all) and each --log setting, interleaved so that the
# machine's drift spreads over all of them; prints the median wall time of each, its ratio to
# --record none, and the files' sizes.
# Usage: perf/record_cost.sh [BUILD_DIR] [SCENARIO] [N]   (results: BENCHMARKS.md, "Recording a run")
set -eu
build=${1:-build} scenario=${2:-bench/scenarios/paper_16_balls.yaml} n=${3:-7}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
configs=("--record none" "--record csv" "--record mcap" "--record all" "--record none --log candump-wall,pcapng,asc")
for ((i = 0; i < n; i++)); do
  for c in "${configs[@]}"; do
    name=$(tr -c 'a-z0-9\n' _ <<<"$c")
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    "$build/tools/hilbench" run "$scenario" $c -q --out "$out/$name" || true
    awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {print b - a}' >> "$out/$name.times"
  done
done
base=
for c in "${configs[@]}"; do
  name=$(tr -c 'a-z0-9\n' _ <<<"$c")
  median=$(sort -n "$out/$name.times" | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  base=${base:-$median}
  sizes=$(cd "$out/$name" && for f in signals.csv run.mcap frames.wall.log frames.pcapng frames.asc; do
    [ -f "$f" ] && awk -v f="$f" -v b="$(stat -c %s "$f")" 'BEGIN {printf "%s %.1f MB  ", f, b / 1e6}'; done; true)
  awk -v c="$c" -v m="$median" -v b="$base" -v s="$sizes" 'BEGIN {printf "%-52s median %.3f s  (%.2fx)  %s\n", c, m, m / b, s}'
done
