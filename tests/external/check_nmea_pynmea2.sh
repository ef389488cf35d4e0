#!/usr/bin/env bash
# A real NMEA parser reads the GNSS the bench writes on a serial port: smoke.yaml for 20 s with
# sensors.gnss.nmea_port on one side of a socat pty pair, `cat` on the other, then
# check_nmea_pynmea2.py compares the capture with the run's frames.log and report.json.
# Usage: check_nmea_pynmea2.sh HILBENCH SOURCE_DIR
set -uo pipefail
bench=$1 src=$(cd "$2" && pwd)
here=$(dirname "$0")
. "$here/pty_pair.sh"
/usr/bin/python3 -c 'import pynmea2' 2>/dev/null || { echo "SKIP: python3-nmea2 missing (scripts/setup.sh)"; exit 77; }
dir=$(mktemp -d) socat_pid= cat_pid=
trap 'kill $socat_pid $cat_pid 2>/dev/null; rm -rf "$dir"' EXIT
pty_pair "$dir" reader gnss
timeout 60 cat "$dir/reader" > "$dir/capture.nmea" &
cat_pid=$!
cat > "$dir/nmea.yaml" <<YAML
extends: $src/bench/scenarios/smoke.yaml
name: smoke_nmea
duration: 20 s
sensors:
  gnss: {nmea_port: $dir/gnss, nmea_sentences: [GGA, RMC, VTG]}
YAML
# 20 s is too short for smoke's mission (exit 1, a failed check); only a run that did not end is an error.
timeout 120 "$bench" run "$dir/nmea.yaml" --out "$dir/out" --quiet
rc=$?
[ $rc -le 1 ] && [ -f "$dir/out/report.json" ] || { echo "hilbench exit $rc"; exit 1; }
sleep 0.5  # what socat still carries
kill $cat_pid 2>/dev/null
/usr/bin/python3 "$here/check_nmea_pynmea2.py" "$dir/capture.nmea" "$dir/out/frames.log" "$dir/out/report.json"
