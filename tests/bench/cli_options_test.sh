#!/usr/bin/env bash
# Every option and positional of every hilbench subcommand, given a value of the wrong type or
# out of range: exit 2 and a message naming the option (or the file), never a run with a
# default, a wrapped number or "internal error". The options are read from each subcommand's
# --help, so an option added without a row here fails this test.
#   cli_options_test.sh HILBENCH SOURCE_DIR
set -u
hilbench=$1 src=$2
scenario=$src/bench/scenarios/smoke.yaml
campaign=$src/fault_injection/campaigns/smoke_campaign.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0 cases=0
declare -A covered

# bad SUBCOMMAND OPTION EXPECTED_TEXT ARGS...: `hilbench SUBCOMMAND ARGS...` exits 2 within 60 s
# and its stderr holds EXPECTED_TEXT; OPTION is the one the case is about.
bad() {
  local sub=$1 option=$2 expected=$3
  shift 3
  covered["$sub $option"]=1
  cases=$((cases + 1))
  local err rc
  err=$(cd "$work" && timeout 60 "$hilbench" "$sub" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ $rc -ne 2 ] || [[ $err != *"$expected"* ]] || [[ $err == *"internal error"* ]]; then
    echo "FAIL: hilbench $sub $*: exit $rc (expected 2), stderr: ${err:0:300} (expected: $expected)"
    failures=$((failures + 1))
  fi
}

quick=(--duration "1 s" --out "$work/run")  # so that a value wrongly taken runs for a moment only
# run
bad run scenario "File does not exist: $work/none.yaml" "$work/none.yaml"
bad run scenario "File is actually a directory" "$work"
bad run scenario "File does not exist" ""
for v in -1 abc 1.5 18446744073709551616 99999999999999999999999 " 5" 0x10; do
  bad run --seed "--seed: expected an integer from 0 to 18446744073709551615, got '$v'" "$scenario" "${quick[@]}" --seed "$v"
done
bad run --seed "--seed: expected a value" "$scenario" "${quick[@]}" --seed ""
for v in abc "5" "-5 s" "0 s" "1e12 s" "nan s" "inf s" "5 parsecs"; do
  bad run --duration "--duration: expected a duration over 0 with its unit" "$scenario" --out "$work/run" --duration "$v"
done
bad run --duration "--duration: expected a value" "$scenario" --duration ""
bad run --out "--out: expected a value" "$scenario" --duration "1 s" --out ""
printf 'x' > "$work/a_file"
bad run --out "$work/a_file/run" "$scenario" --duration "1 s" --out "$work/a_file/run"  # a folder under a file
for v in bogus "exec:" "qemu:" "exec:$work/no_such_program {link}"; do
  bad run --firmware "firmware" "$scenario" "${quick[@]}" --firmware "$v"
done
bad run --firmware "--firmware: expected a value" "$scenario" "${quick[@]}" --firmware ""
bad run --link "link: 'bogus://x'" "$scenario" "${quick[@]}" --firmware "exec:/bin/true" --link "bogus://x"
bad run --link "link: the in-process reference firmware has no link" "$scenario" "${quick[@]}" --link "unix"
bad run --link "--link: expected a value" "$scenario" "${quick[@]}" --firmware "exec:/bin/true" --link ""
bad run --delivery "--delivery: expected declared, exact or latched, not 'sometimes'" "$scenario" "${quick[@]}" --delivery sometimes
bad run --delivery "--delivery: expected a value" "$scenario" "${quick[@]}" --delivery ""
for v in "5 s" "x+y" "+" "5 s+"; do
  bad run --test-bench-stall "--test-bench-stall: expected AT+FOR" "$scenario" "${quick[@]}" --test-bench-stall "$v"
done
for flag in --realtime --quiet --json; do
  bad run "$flag" "Could not convert: $flag = maybe" "$scenario" "${quick[@]}" "$flag=maybe"
done
# CLI11 leaves a hidden option unnamed in its message
bad run --exit-with-parent "Could not convert:  = maybe" "$scenario" "${quick[@]}" --exit-with-parent=maybe
bad run --record "--record: bogus not in {none,csv,mcap,all}" "$scenario" "${quick[@]}" --record bogus
bad run --record "--record:  not in {none,csv,mcap,all}" "$scenario" "${quick[@]}" --record ""
bad run --log "--log: blf not in {candump,candump-wall,pcapng,asc}" "$scenario" "${quick[@]}" --log blf
bad run --log "--log: pcap not in {candump,candump-wall,pcapng,asc}" "$scenario" "${quick[@]}" --log asc,pcap
bad run --no-such-option "The following argument was not expected: --no-such-option" "$scenario" --no-such-option

# check
bad check scenario "File does not exist" "$work/none.yaml"
bad check --scenario "--scenario: File does not exist" --scenario "$work/none.yaml"
printf 'plant:\n  scatter: {count: many}\n' > "$work/bad.yaml"
bad check scenario "bad.yaml:2:20: plant.scatter.count" "$work/bad.yaml"
bad check --log "--log: File does not exist" "$scenario" --log "$work/none.log"
bad check --log "$scenario:1: expected '(sec.usec) CHANNEL ID#DATA'" "$scenario" --log "$scenario"
"$hilbench" run "$scenario" --duration "2 s" --out "$work/recorded" -q > /dev/null 2>&1
bad check --truth "--truth: File does not exist" "$scenario" --log "$work/recorded/frames.log" --truth "$work/none.bin"
bad check --truth "not a truth log" "$scenario" --log "$work/recorded/frames.log" --truth "$scenario"
bad check --truth "--truth, --out and --record go with --log" "$scenario" --truth "$work/recorded/truth.bin"
bad check --out "--out: expected a value" "$scenario" --log "$work/recorded/frames.log" --out ""
bad check --out "--truth, --out and --record go with --log" "$scenario" --out "$work/again"
bad check --record "--record: needs --out and the run's truth.bin" "$scenario" --log "$work/recorded/frames.log" --record csv
bad check --record "--record go with --log" "$scenario" --record csv
bad check --record "--record: mp4 not in {none,csv,mcap,all}" "$scenario" --log "$work/recorded/frames.log" --record mp4
bad check --quiet "Could not convert: --quiet = maybe" "$scenario" --quiet=maybe
bad check --json "Could not convert: --json = maybe" "$scenario" --json=maybe

# campaign
bad campaign campaign "File does not exist" "$work/none.yaml"
bad campaign campaign "schema: unknown key" "$work/recorded/report.json"
for v in 0 257 -1 abc 1.5; do
  bad campaign --jobs "--jobs: Value $v not in range 1 to 256" "$campaign" --out "$work/c" --jobs "$v"
done
for v in 1/3x a/b "1 / 3" 3 "1/99999999999999999999" /3 1/; do
  bad campaign --shard "--shard: expected K/N, e.g. 2/8, got '$v'" "$campaign" --out "$work/c" --shard "$v"
done
for v in 0/3 4/3 1/0; do
  bad campaign --shard "--shard: expected K/N with 1 <= K <= N" "$campaign" --out "$work/c" --shard "$v"
done
bad campaign --shard "--shard: expected a value" "$campaign" --out "$work/c" --shard ""
bad campaign --out "--out: expected a value" "$campaign" --out ""
bad campaign --db "$work/no_such_dir/c.db: cannot open the database" "$campaign" --out "$work/c" --db "$work/no_such_dir/c.db"
bad campaign --db "$scenario: sqlite: file is not a database" "$campaign" --out "$work/c" --db "$scenario"
bad campaign --db "--db: expected a value" "$campaign" --out "$work/c" --db ""
bad campaign --firmware "--firmware: expected 'reference'" "$campaign" --out "$work/c" --firmware bogus
bad campaign --firmware "--firmware: expected a value" "$campaign" --out "$work/c" --firmware ""
bad campaign --quiet "Could not convert: --quiet = maybe" "$campaign" --out "$work/c" --quiet=maybe
[ ! -e "$work/c/campaign.db" ] || { echo "FAIL: a refused campaign left a database"; failures=$((failures + 1)); }

# merge, report, compare
bad merge databases "merge: expected OUT.db and at least one shard database" "$work/out.db"
bad merge databases "$work/none.db: no such database" "$work/out.db" "$work/none.db"
bad merge databases "$scenario: sqlite: file is not a database" "$work/out.db" "$scenario"
bad merge databases "$work: cannot open the database" "$work/out.db" "$work"
bad report database "$work/none.db: no such database" "$work/none.db"
bad report database "$scenario: sqlite: file is not a database" "$scenario"
"$hilbench" campaign "$campaign" --out "$work/done" --shard 1/8 -q > /dev/null 2>&1
bad report --html "--html: expected a value" "$work/done/campaign.db" --html ""
bad report --html "$work/a_file" "$work/done/campaign.db" --html "$work/a_file/html"
bad report --junit "--junit: expected a value" "$work/done/campaign.db" --junit ""
bad report --junit "$work/no_such_dir/junit.xml" "$work/done/campaign.db" --junit "$work/no_such_dir/junit.xml"
bad compare a "$work/none.db: no such database" "$work/none.db" "$work/done/campaign.db"
bad compare b "$scenario: sqlite: file is not a database" "$work/done/campaign.db" "$scenario"

# Every option that --help lists has a case above.
for sub in run check campaign merge report compare; do
  help=$("$hilbench" "$sub" --help)
  options=$(sed -n '/^Options:/,$p' <<<"$help" | grep -oE '^  (-[a-z],)?--[a-z-]+' | sed -E 's/^  (-[a-z],)?//' | grep -v '^--help$')
  positionals=$(sed -n '/^Positionals:/,/^$/p' <<<"$help" | grep -oE '^  [a-z]+' | tr -d ' ')
  for o in $options $positionals; do
    [ -n "${covered["$sub $o"]:-}" ] || { echo "FAIL: hilbench $sub $o has no bad-value case here"; failures=$((failures + 1)); }
  done
done
# Hidden options are not in --help: run's --test-bench-stall and --exit-with-parent are covered above.

if [ $failures -eq 0 ]; then echo "PASS: $cases bad values over every option of every subcommand: exit 2 and a message naming it"; fi
exit $((failures > 0))
