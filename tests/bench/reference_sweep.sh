#!/usr/bin/env bash
# The reference firmware passes every shipped scenario, and the mutation suite's own, for seeds
# 1-10: the budgets of the checks were set from these runs, and a budget the reference cannot meet
# would make every verdict on a user's firmware meaningless. Prints each failing run's checks.
# usage: reference_sweep.sh HILBENCH SOURCE_DIR
set -u
bench=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
runs=()
for s in "$src"/bench/scenarios/*.yaml "$src"/tests/mutation/*.yaml; do
  for seed in 1 2 3 4 5 6 7 8 9 10; do runs+=("$s $seed"); done
done
printf '%s\n' "${runs[@]}" | xargs -P "$(nproc)" -L 1 sh -c '
  out="$0.$1"; out="'"$work"'/$(basename "$out")"
  if ! timeout 120 "'"$bench"'" run "$0" --seed "$1" --quiet --out "$out" 2>/dev/null; then
    echo "FAIL $(basename "$0") seed $1: $(grep -o "\"reason\": \"[^\"]*\"" "$out/report.json" 2>/dev/null)"
    exit 1
  fi' && echo "reference sweep: ${#runs[@]} runs, all pass"
