#!/usr/bin/env bash
# The "run it" command: builds what is needed and runs the paper's physical test — 16 balls
# scattered in the field, the reference firmware collecting them in trips of 8 and serving them
# at the clearing point — as a full bench run, then says where the reports are. Arguments go to
# `hilbench run` (try --seed 3, --firmware "exec:build/firmware/targets/host/hil_fw_host").
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh >/dev/null
build=${HIL_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target hilbench --parallel "$(nproc)" >/dev/null
exec "$build/tools/hilbench" run bench/scenarios/paper_16_balls.yaml --out out/paper_16_balls "$@"
