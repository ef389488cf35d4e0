#!/usr/bin/env bash
# gpsd reads the GNSS the bench writes as NMEA, as it reads a receiver on a UART. A lockstep run
# writes 20 s of fixes in a fraction of a second, faster than gpsd takes a device in, so the
# capture (nmea_capture.sh) is replayed into a second pty pair one fix per 20 ms (5x real time)
# with gpsd on its other end; gpspipe collects the TPV reports and check_nmea_gpsd.py matches
# each with the run's GNSS_FIX frames.
# Usage: check_nmea_gpsd.sh HILBENCH SOURCE_DIR
set -uo pipefail
bench=$1 src=$(cd "$2" && pwd)
here=$(dirname "$0")
. "$here/pty_pair.sh"
. "$here/nmea_capture.sh"
command -v gpsd >/dev/null && command -v gpspipe >/dev/null || { echo "SKIP: gpsd / gpspipe missing (scripts/setup.sh)"; exit 77; }
dir=$(mktemp -d) socat_pid= replay_pid= gpsd_pid= pipe_pid=
trap 'kill $socat_pid $replay_pid $gpsd_pid $pipe_pid 2>/dev/null; rm -rf "$dir"' EXIT
capture_nmea "$bench" "$src" "$dir"
kill $socat_pid 2>/dev/null
mkdir "$dir/replay"
pty_pair "$dir/replay" device host
replay_pid=$socat_pid
port=$((20000 + $$ % 20000))
gpsd -N -n -b -S $port -F "$dir/gpsd.sock" "$dir/replay/device" > "$dir/gpsd.log" 2>&1 &
gpsd_pid=$!
for _ in $(seq 100); do gpspipe -w -n 1 localhost:$port > /dev/null 2>&1 && break; sleep 0.1; done
timeout 30 gpspipe -w localhost:$port > "$dir/tpv.json" 2> "$dir/gpspipe.err" &
pipe_pid=$!
sleep 0.5
/usr/bin/python3 - "$dir/capture.nmea" "$dir/replay/host" <<'PY'
import sys, time
fixes = open(sys.argv[1], "rb").read().split(b"\r\n$GNGGA")
with open(sys.argv[2], "wb", buffering=0) as out:
    for i, f in enumerate(fixes):
        out.write((b"" if i == 0 else b"$GNGGA") + f + (b"\r\n" if i + 1 < len(fixes) else b""))
        time.sleep(0.02)
PY
sleep 1
kill $pipe_pid 2>/dev/null
/usr/bin/python3 "$here/check_nmea_gpsd.py" "$dir/tpv.json" "$dir/out/frames.log" || { tail -5 "$dir/gpsd.log"; exit 1; }
