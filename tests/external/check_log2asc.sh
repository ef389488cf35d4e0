#!/usr/bin/env bash
# can-utils' log2asc converts hilbench's candump log without complaint, frame for frame.
# Usage: check_log2asc.sh frames.log frames.jsonl
set -euo pipefail
log=$1 jsonl=$2
command -v log2asc >/dev/null || { echo "SKIP: can-utils is not installed"; exit 77; }
out=$(mktemp --suffix=.asc)
trap 'rm -f "$out"' EXIT
log2asc -I "$log" -O "$out" b2f f2b
frames=$(grep -cE '^ *[0-9]+\.[0-9]+ +[0-9]+ +[0-9A-Fa-f]+x? +(Rx|Tx)' "$out" || true)
want=$(grep -c . "$jsonl")
[ "$frames" -eq "$want" ] || { echo "log2asc wrote $frames frames, the log has $want"; head "$out"; exit 1; }
echo "log2asc: $frames frames converted"
