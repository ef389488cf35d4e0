#!/usr/bin/env bash
# The paper's Table 10 protocol on the bench: paper_16_balls.yaml over seeds 1..N (default 10)
# with the reference firmware, then SuccessRate (eq. 24: t < T_limit) and SpeedRate (eq. 27), and
# the paper_arc.yaml pose error (Table 9). Prints the tables RESULTS.md quotes.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${HIL_BUILD_DIR:-build}
seeds=${1:-10}
out=${HIL_RESULTS_OUT:-out/paper_results}
mkdir -p "$out"
for s in $(seq 1 "$seeds"); do
  "$build/tools/hilbench" run bench/scenarios/paper_16_balls.yaml --seed "$s" --out "$out/seed$s" --quiet || true
done
"$build/tools/hilbench" run bench/scenarios/paper_arc.yaml --out "$out/arc" --quiet || true
python3 - "$out" "$seeds" <<'PY'
import json, sys
out, n = sys.argv[1], int(sys.argv[2])
rows, ok, rates = [], 0, []
for s in range(1, n + 1):
    r = json.load(open(f"{out}/seed{s}/report.json"))
    m = r["metrics"]
    success = m["mission.success"] == 1 and m["mission.cleared"] == m["mission.balls"]
    ok += success
    rates.append(m["mission.speed_rate"])
    rows.append(f"| {s} | {r['verdict']} | {int(m['mission.cleared'])}/{int(m['mission.balls'])} | {m['mission.route_m']:.2f} | "
                f"{m['mission.t_s']:.1f} | {m['mission.t_limit_s']:.1f} | {m['mission.mean_speed']:.3f} | {m['mission.speed_rate']:.3f} | "
                f"{int(m['serve.serves'])} | {m['estimator.mean_m']:.3f} |")
print("| seed | verdict | cleared | s_p (m) | t (s) | T_limit (s) | v_mean (m/s) | SpeedRate | serves | pose error mean (m) |")
print("|---|---|---|---|---|---|---|---|---|---|")
print("\n".join(rows))
print(f"\nSuccessRate {ok}/{n} = {ok / n:.2f} (paper 1.0); SpeedRate mean {sum(rates) / n:.3f}, "
      f"range {min(rates):.3f}–{max(rates):.3f} (paper 0.82491)")
a = json.load(open(f"{out}/arc/report.json"))["metrics"]
print(f"paper_arc: pose error mean {a['estimator.mean_m'] * 100:.2f} cm, max {a['estimator.max_m'] * 100:.2f} cm "
      f"(paper 5.79 / 9.98 cm), heading max {a['estimator.heading_max_rad']:.4f} rad")
PY
