#!/usr/bin/env bash
# The test command: installs what is missing, configures, builds (warnings are errors) and runs
# the whole ctest suite. Extra arguments go to ctest, e.g. `scripts/test.sh -L plant`.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh

build=${HIL_BUILD_DIR:-build}
jobs=$(nproc)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHIL_WERROR=ON
cmake --build "$build" --parallel "$jobs"
ctest --test-dir "$build" --output-on-failure --parallel "$jobs" --timeout 300 "$@"
