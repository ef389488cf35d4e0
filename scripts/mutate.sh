#!/usr/bin/env bash
# The bench's mutation suite: builds hilbench if needed, then runs tests/mutation/mutate.py
# (one line per mutant: caught by / MISSED, then the score). Extra arguments go to mutate.py,
# e.g. `scripts/mutate.sh --only omega-sign`, `--jobs 1`, `--fresh`, `--check-only`.
set -euo pipefail
cd "$(dirname "$0")/.."

build=${HIL_BUILD_DIR:-build}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
# Only the bench is needed from the main build; the mutants build in their own worker dirs.
cmake --build "$build" --target hilbench -j "${HIL_MUTATION_BUILD_JOBS:-2}"
exec /usr/bin/python3 tests/mutation/mutate.py --bench "$build/tools/hilbench" "$@"
