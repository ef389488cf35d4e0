#!/usr/bin/env bash
# Fuzzes one target of tests/fuzz (or `all`, as many at a time as there are cores) for SECONDS each, with
# libFuzzer, ASan and UBSan under Debian's clang (scripts/setup.sh installs it), in the sanitized
# tree that `scripts/test.sh --sanitize` also uses (build-sanitize/, or $HIL_SANITIZED_BUILD_DIR;
# scripts/sanitized-build.sh). The corpus starts from the target's seeds — the project's own
# files and frames — and grows in build-sanitize/corpus/TARGET between runs.
# Fails (exit 1) on a crash, a sanitizer report, a failed requirement, a hang (an input over
# 10 s) or more than 2 GB of memory; the input that did it is left in build-sanitize/findings/TARGET/.
# Once its defect is fixed, the input goes to tests/fuzz/regressions/TARGET/, which the normal
# suite replays.
#   scripts/fuzz.sh TARGET SECONDS      e.g. scripts/fuzz.sh dbc 60
#   scripts/fuzz.sh all SECONDS         every target, as CI runs them (15 s each)
#   scripts/fuzz.sh list                the targets
set -euo pipefail
cd "$(dirname "$0")/.."

targets=$(sed -n 's/^set(HIL_FUZZ_TARGETS \(.*\))$/\1/p' tests/fuzz/CMakeLists.txt)
if [ "${1:-}" = list ]; then echo "$targets"; exit 0; fi
if [ $# -ne 2 ] || ! [[ $2 =~ ^[0-9]+$ ]] || [ "$2" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh TARGET|all SECONDS   (targets: $targets)" >&2; exit 2
fi
what=$1 seconds=$2
if [ "$what" = all ]; then run=$targets
elif [[ " $targets " == *" $what "* ]]; then run=$what
else echo "fuzz.sh: no target '$what' (targets: $targets)" >&2; exit 2
fi
. scripts/sanitized-build.sh
build=$sanitized_build_dir
sanitized_configure || exit 2
cmake --build "$build" --parallel "$(nproc)" --target $(for t in $run; do echo "hil_fuzz_$t"; done)

# One target: its seeds, then libFuzzer for $seconds; its summary on stdout, its log's tail on a
# finding. The targets run $(nproc) at a time: each libFuzzer process is single-threaded.
fuzz_one() {
  local t=$1 bin=$build/tests/fuzz/hil_fuzz_$1
  local corpus=$build/corpus/$t findings=$build/findings/$t regressions=tests/fuzz/regressions/$t
  mkdir -p "$corpus" "$findings"
  HIL_FUZZ_SEEDS_OUT=$build/seeds/$t "$bin" > /dev/null
  [ -d "$regressions" ] || regressions=
  if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$findings/" "$corpus" "$build/seeds/$t" $regressions > "$build/$t.log" 2>&1; then
    echo "fuzz.sh: $t for $seconds s: $(grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/$t.log" | tr '\n' ' ')"
  else
    tail -n 40 "$build/$t.log"
    echo "fuzz.sh: $t FOUND A DEFECT; the input is in $findings/ (the log: $build/$t.log)" >&2
    return 1
  fi
}

export -f fuzz_one
export build seconds
printf '%s\n' $run | xargs -P "$(nproc)" -I{} bash -c 'fuzz_one {}' || exit 1
