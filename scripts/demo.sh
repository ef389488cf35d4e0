#!/usr/bin/env bash
# The "run it" command: builds what is needed and runs the plant-only demo (the robot collects
# 16 scattered balls in trips of 8 and serves them at the clearing point). Arguments go to the
# demo; try --help.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh >/dev/null
build=${HIL_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target hil_plant_demo --parallel "$(nproc)" >/dev/null
exec "$build/tools/hil_plant_demo" "$@"
