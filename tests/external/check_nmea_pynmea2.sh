#!/usr/bin/env bash
# A real NMEA parser reads the GNSS the bench writes on a serial port: check_nmea_pynmea2.py
# compares a 20 s capture (nmea_capture.sh) with the run's frames.log and report.json; with
# `faults`, the run has gnss garbage (8-12 s), fix_loss (14-16 s) and dropout (17-18 s) windows,
# and check_nmea_faults.py finds each in what pynmea2 reads.
# Usage: check_nmea_pynmea2.sh HILBENCH SOURCE_DIR [faults]
set -uo pipefail
bench=$1 src=$(cd "$2" && pwd) mode=${3:-}
here=$(dirname "$0")
. "$here/pty_pair.sh"
. "$here/nmea_capture.sh"
/usr/bin/python3 -c 'import pynmea2' 2>/dev/null || { echo "SKIP: python3-nmea2 missing (scripts/setup.sh)"; exit 77; }
dir=$(mktemp -d) socat_pid=
trap 'kill $socat_pid 2>/dev/null; rm -rf "$dir"' EXIT
if [ "$mode" = faults ]; then
  capture_nmea "$bench" "$src" "$dir" 'faults:
  - {target: gnss, mode: garbage, at: 8 s, for: 4 s}
  - {target: gnss, mode: fix_loss, at: 14 s, for: 2 s}
  - {target: gnss, mode: dropout, at: 17 s, for: 1 s}'
  /usr/bin/python3 "$here/check_nmea_faults.py" "$dir/capture.nmea" "$dir/out/report.json"
else
  capture_nmea "$bench" "$src" "$dir"
  /usr/bin/python3 "$here/check_nmea_pynmea2.py" "$dir/capture.nmea" "$dir/out/frames.log" "$dir/out/report.json"
fi
