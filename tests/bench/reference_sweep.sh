#!/usr/bin/env bash
# The reference firmware passes every shipped scenario, and the mutation suite's own, for seeds
# 1-10: the budgets of the checks were set from these runs, and a budget the reference cannot meet
# would make every verdict on a user's firmware meaningless. Each run goes twice, with the inputs
# latched as the firmware declares and forced exact (docs/lockstep.md): both must pass, and every
# check must give the same verdict in both. Prints each failing run's reason.
# usage: reference_sweep.sh HILBENCH SOURCE_DIR
set -u
bench=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
runs=()
for s in "$src"/bench/scenarios/*.yaml "$src"/tests/mutation/*.yaml; do
  for seed in 1 2 3 4 5 6 7 8 9 10; do
    for delivery in declared exact; do runs+=("$s $seed $delivery"); done
  done
done
printf '%s\n' "${runs[@]}" | xargs -P "$(nproc)" -L 1 sh -c '
  out="'"$work"'/$(basename "$0").$1.$2"
  if ! timeout 120 "'"$bench"'" run "$0" --seed "$1" --delivery "$2" --quiet --out "$out" 2>/dev/null; then
    echo "FAIL $(basename "$0") seed $1 ($2 delivery): $(grep -o "\"reason\": \"[^\"]*\"" "$out/report.json" 2>/dev/null)"
    exit 1
  fi
  rm -f "$out/frames.log" "$out/truth.bin" "$out/signals.csv"  # only report.json is read: 140 runs would hold 2 GB' || exit 1
# The same verdict from every check in both deliveries.
python3 - "$work" <<'PY' || exit 1
import json, pathlib, sys
work = pathlib.Path(sys.argv[1])
def verdicts(d):
    r = json.loads((d / "report.json").read_text())
    return r["verdict"], {c["name"]: c["passed"] for c in r["checks"]}
differ = 0
for declared in sorted(work.glob("*.declared")):
    exact = declared.with_suffix(".exact")
    if verdicts(declared) != verdicts(exact):
        differ += 1
        print(f"DIFFER {declared.name[:-9]}: latched {verdicts(declared)} exact {verdicts(exact)}")
sys.exit(1 if differ else 0)
PY
echo "reference sweep: ${#runs[@]} runs (each latched and exact), all pass with the same verdicts"
