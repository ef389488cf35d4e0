#!/usr/bin/env bash
# hilbench's command line as CI uses it: exit statuses, report files, --json, error messages.
set -u
hilbench=$1 src=$2 scripted=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$hilbench" run "$src/bench/scenarios/smoke.yaml" --out "$out/smoke" --quiet; rc=$?
[ $rc -eq 0 ] || fail "smoke: exit $rc, expected 0"
for f in report.json junit.xml frames.log trajectory.png; do [ -s "$out/smoke/$f" ] || fail "smoke: no $f"; done

"$hilbench" run "$src/bench/scenarios/smoke.yaml" --out "$out/json" --duration "20 s" --json > "$out/report.json"; rc=$?
python3 - "$out/report.json" <<'PY' || fail "--json output is not the report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["schema"] == "hilbench.report/1" and r["seed"] == 1, r
assert abs(r["sim_time_s"] - 20.0) < 0.01, r["sim_time_s"]
assert {c["name"] for c in r["checks"]} >= {"commands", "cycles", "serve", "mission", "estimator", "safety"}
PY
[ $rc -eq 1 ] || fail "a 20 s smoke run cannot clear its balls: exit $rc, expected 1"

# --log: the wall-time candump log, pcapng and ASC beside frames.log, every frame in each; pcapng's
# and ASC's times at the run's wall start.
"$hilbench" run "$src/bench/scenarios/smoke.yaml" --out "$out/logs" --quiet --duration "5 s" --log candump-wall,pcapng,asc; rc=$?
[ $rc -eq 1 ] || fail "--log: exit $rc, expected 1 (5 s cannot clear the balls)"
frames=$(wc -l < "$out/logs/frames.log")
[ "$(wc -l < "$out/logs/frames.wall.log")" -eq "$frames" ] || fail "--log: frames.wall.log has not frames.log's $frames frames"
[ "$(grep -c '^ *[0-9]*\.[0-9]* [12] ' "$out/logs/frames.asc")" -eq "$frames" ] || fail "--log: frames.asc has not frames.log's $frames frames"
started=$(python3 -c 'import json,sys,datetime; s=json.load(open(sys.argv[1]))["bench"]["started_utc"]; print(int(datetime.datetime.strptime(s, "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc).timestamp()))' "$out/logs/report.json")
if command -v tshark > /dev/null; then
  epochs=$(tshark -r "$out/logs/frames.pcapng" -T fields -e frame.time_epoch 2>/dev/null)
  [ "$(wc -l <<<"$epochs")" -eq "$frames" ] || fail "--log: tshark reads $(wc -l <<<"$epochs") frames of the pcapng, not $frames"
  first=$(head -1 <<<"$epochs" | cut -d. -f1)
  [ "$first" -ge $((started - 5)) ] && [ "$first" -le $((started + 120)) ] || fail "--log: the pcapng starts at $first, the run at $started"
fi
"$hilbench" run "$src/bench/scenarios/smoke.yaml" --log bogus --duration "1 s" -q --out "$out/bogus" 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "--log bogus: exit $rc, expected 2"

"$hilbench" run "$src/bench/scenarios/smoke.yaml" --out "$out/garbage" --quiet --duration "3 s" \
  --firmware "exec:$scripted {link} --garbage"; rc=$?
[ $rc -eq 1 ] || fail "a firmware failing checks: exit $rc, expected 1"
grep -q '<failure' "$out/garbage/junit.xml" || fail "junit.xml lists no failure"

# A recorded run judged again offline: the run's exit status, the same report files.
"$hilbench" check "$src/bench/scenarios/smoke.yaml" --log "$out/smoke/frames.log" --out "$out/again" --quiet; rc=$?
[ $rc -eq 0 ] || fail "smoke rechecked: exit $rc, expected 0"
for f in report.json junit.xml trajectory.png; do [ -s "$out/again/$f" ] || fail "smoke rechecked: no $f"; done
grep -q '"rechecked_from": ".*truth.bin"' "$out/again/report.json" || fail "smoke rechecked: report.json does not say from what"
"$hilbench" check "$src/bench/scenarios/smoke.yaml" --log "$out/garbage/frames.log" --quiet; rc=$?
[ $rc -eq 1 ] || fail "garbage rechecked: exit $rc, expected 1"
mkdir "$out/frames_only" && cp "$out/smoke/frames.log" "$out/frames_only/"
msg=$("$hilbench" check "$src/bench/scenarios/smoke.yaml" --log "$out/frames_only/frames.log"); rc=$?
[ $rc -eq 0 ] || fail "frames alone: exit $rc, expected 0"
echo "$msg" | grep -q "not judged: serve, mission" || fail "frames alone: the truth-based checks are not named: $msg"
msg=$("$hilbench" check "$src/bench/scenarios/smoke.yaml" --truth "$out/smoke/truth.bin" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "--truth without --log: exit $rc, expected 2"
echo "$msg" | grep -q "go with --log" || fail "--truth without --log message: $msg"

printf 'plant:\n  scatter: {count: -3}\n' > "$out/bad.yaml"
msg=$("$hilbench" check "$out/bad.yaml" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "bad scenario: exit $rc, expected 2"
echo "$msg" | grep -q "bad.yaml:2:20: plant.scatter.count" || fail "bad scenario message: $msg"
printf 'plant:\n  chassis: {mass: heavy}\n' > "$out/bad2.yaml"
msg=$("$hilbench" run "$out/bad2.yaml" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "wrong type: exit $rc, expected 2"
echo "$msg" | grep -q "bad2.yaml:2:19: plant.chassis.mass" || fail "wrong type message: $msg"
"$hilbench" run 2>/dev/null; rc=$?; [ $rc -eq 2 ] || fail "no scenario: exit $rc, expected 2"
"$hilbench" run "$src/bench/scenarios/smoke.yaml" --no-such-option 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "an unknown option: exit $rc, expected 2"
"$hilbench" run "$src/bench/scenarios/smoke.yaml" --seed -1 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "--seed -1: exit $rc, expected 2"
"$hilbench" --help > /dev/null; rc=$?; [ $rc -eq 0 ] || fail "--help: exit $rc, expected 0"
msg=$("$hilbench" run "$src/bench/scenarios/smoke.yaml" --link bogus://x 2>&1); rc=$?
[ $rc -eq 2 ] || fail "--link with the in-process firmware: exit $rc, expected 2"
echo "$msg" | grep -q "link: the in-process reference firmware has no link" || fail "--link message: $msg"
echo "hilbench CLI: exit statuses, reports and messages as documented"
