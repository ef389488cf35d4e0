#!/usr/bin/env bash
# A real NMEA parser reads the GNSS the bench writes on a serial port: check_nmea_pynmea2.py
# compares a 20 s capture (nmea_capture.sh) with the run's frames.log and report.json.
# Usage: check_nmea_pynmea2.sh HILBENCH SOURCE_DIR
set -uo pipefail
bench=$1 src=$(cd "$2" && pwd)
here=$(dirname "$0")
. "$here/pty_pair.sh"
. "$here/nmea_capture.sh"
/usr/bin/python3 -c 'import pynmea2' 2>/dev/null || { echo "SKIP: python3-nmea2 missing (scripts/setup.sh)"; exit 77; }
dir=$(mktemp -d) socat_pid=
trap 'kill $socat_pid 2>/dev/null; rm -rf "$dir"' EXIT
capture_nmea "$bench" "$src" "$dir"
/usr/bin/python3 "$here/check_nmea_pynmea2.py" "$dir/capture.nmea" "$dir/out/frames.log" "$dir/out/report.json"
