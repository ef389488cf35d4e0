#!/usr/bin/env bash
# A real NMEA parser reads the GNSS the bench writes on a serial port: check_nmea_pynmea2.py
# compares a 20 s capture (nmea_capture.sh) with the run's frames.log and report.json; with
# `garbage`, the run has a gnss garbage window (8-12 s) and check_nmea_garbage.py finds that
# pynmea2 rejects exactly the sentences the run damaged.
# Usage: check_nmea_pynmea2.sh HILBENCH SOURCE_DIR [garbage]
set -uo pipefail
bench=$1 src=$(cd "$2" && pwd) mode=${3:-}
here=$(dirname "$0")
. "$here/pty_pair.sh"
. "$here/nmea_capture.sh"
/usr/bin/python3 -c 'import pynmea2' 2>/dev/null || { echo "SKIP: python3-nmea2 missing (scripts/setup.sh)"; exit 77; }
dir=$(mktemp -d) socat_pid=
trap 'kill $socat_pid 2>/dev/null; rm -rf "$dir"' EXIT
if [ "$mode" = garbage ]; then
  capture_nmea "$bench" "$src" "$dir" 'faults:
  - {target: gnss, mode: garbage, at: 8 s, for: 4 s}'
  /usr/bin/python3 "$here/check_nmea_garbage.py" "$dir/capture.nmea" "$dir/out/report.json"
else
  capture_nmea "$bench" "$src" "$dir"
  /usr/bin/python3 "$here/check_nmea_pynmea2.py" "$dir/capture.nmea" "$dir/out/frames.log" "$dir/out/report.json"
fi
