#!/usr/bin/env bash
# The test command: installs what is missing, configures, builds (warnings are errors) and runs
# the whole ctest suite. Extra arguments go to ctest, e.g. `scripts/test.sh -L plant`. Each tree
# keeps its last results in ctest-junit.xml (scripts/reliability.py reads them).
#   scripts/test.sh --sanitize   the suite built with clang's ASan + UBSan (every report fatal),
#                                in build-sanitize/ (scripts/sanitized-build.sh; the fuzz targets
#                                are built there too). Left out: the real-time tests, whose budgets
#                                judge wall-clock lateness; the mutation tests (their own builds);
#                                the ten-seed sweep (the same code as one seed, ten times)
#   scripts/test.sh --tsan       ThreadSanitizer, in build-tsan/: the firmware interface's tests —
#                                the transport contract suite, the in-process link, lockstep —
#                                where the tests' peer threads meet the bench's code (the bench
#                                itself has no threads; a campaign's workers are processes)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=plain
case "${1:-}" in
  --sanitize) mode=asan; shift ;;
  --tsan) mode=tsan; shift ;;
esac

bash scripts/setup.sh

# A disk that fills mid-suite fails tests far from the cause (a CI run once failed a sweep and a
# build that way): say up front how much room there is. A whole .ci/run took 3.4 GB at its peak
# (2026-12-22: the three build trees, the mutation workers' trees, the runs' outputs in the
# temporary folder); below 5 GB free, a warning.
for dir in . "${TMPDIR:-/tmp}"; do
  free_kb=$(df -Pk "$dir" | awk 'NR == 2 {print $4}')
  if [ "$free_kb" -lt $((5 << 20)) ]; then
    echo "test.sh: WARNING: only $((free_kb >> 20)) GB free in $(cd "$dir" && pwd); the whole CI needs about 4 GB" >&2
  fi
done

jobs=$(nproc)
sanitize_skip="realtime|mutation|sweep"
case $mode in
  plain)
    build=${HIL_BUILD_DIR:-build}
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIL_WERROR=ON
    cmake --build "$build" --parallel "$jobs"
    ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --timeout 300 --output-junit ctest-junit.xml "$@"
    ;;
  asan)
    . scripts/sanitized-build.sh
    sanitized_configure
    cmake --build "$sanitized_build_dir" --parallel "$jobs"
    ctest --test-dir "$sanitized_build_dir" --output-on-failure --parallel "$jobs" --timeout 600 --output-junit ctest-junit.xml -LE "$sanitize_skip" "$@"
    ;;
  tsan)
    build=${HIL_TSAN_BUILD_DIR:-build-tsan}
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIL_WERROR=ON -DHIL_BUILD_PERF=OFF \
      -DHIL_SANITIZE=thread
    cmake --build "$build" --parallel "$jobs" --target hil_firmware_iface_tests hil_dbc
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
    ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --timeout 600 --output-junit ctest-junit.xml -L firmware_iface "$@"
    ;;
esac
