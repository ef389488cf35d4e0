#!/usr/bin/env bash
# SIGINT to a campaign whose workers are still waiting for their firmware to connect: the
# campaign ends within seconds, and neither a firmware process nor a worker's socket file is
# left behind (issue 17: they were orphaned under PID 1). The campaign runs in a session of its
# own, so everything it started can be counted by session id.
#   campaign_interrupt.sh HILBENCH
set -u
hilbench=$1
dir=$(mktemp -d)
sid=
trap '[ -n "$sid" ] && pkill -KILL -s "$sid"; rm -rf "$dir"' EXIT
cat > "$dir/never.yaml" <<YAML
firmware: exec:/bin/sh -c "exec sleep 300"
duration: 5 s
plant: {balls: [[1, 1]]}
YAML
cat > "$dir/campaign.yaml" <<YAML
name: interrupted
scenarios: [never.yaml]
seeds: [1, 2]
fault_sets: []
YAML
setsid "$hilbench" campaign "$dir/campaign.yaml" --out "$dir/out" --jobs 2 --quiet > "$dir/stdout" 2> "$dir/stderr" &
leader=$!
sid=$leader  # setsid made the campaign its session's leader
firmware=0
for _ in $(seq 100); do  # until both workers' firmware (sleep 300, never connecting) is up
  firmware=$(pgrep -s "$sid" -x sleep | wc -l)
  [ "$firmware" -ge 2 ] && break
  sleep 0.1
done
echo "running: $(pgrep -s "$sid" | wc -l) processes in the campaign's session, $firmware of them firmware"
if [ "$firmware" -lt 2 ]; then echo "FAIL: the workers' firmware never started"; cat "$dir/stderr"; exit 1; fi
sockets=()  # each worker's link socket, /tmp/hilbench-PID.sock (bench/firmware_attachment.cpp)
for pid in $(pgrep -s "$sid" -x hilbench); do
  [ -S "/tmp/hilbench-$pid.sock" ] && sockets+=("/tmp/hilbench-$pid.sock")
done
echo "the workers' sockets: ${sockets[*]}"
[ ${#sockets[@]} -ge 2 ] || { echo "FAIL: expected a socket per worker"; exit 1; }
kill -INT "$leader"
for _ in $(seq 150); do kill -0 "$leader" 2>/dev/null || break; sleep 0.1; done
status=0
if kill -0 "$leader" 2>/dev/null; then echo "FAIL: the campaign still runs 15 s after SIGINT"; status=1; fi
sleep 0.5
left=$(pgrep -s "$sid" | wc -l)
echo "after SIGINT: $left processes left"
[ "$left" -eq 0 ] || { echo "FAIL: processes outlived the campaign:"; ps -o pid,ppid,cmd -s "$sid"; status=1; }
for s in "${sockets[@]}"; do [ ! -e "$s" ] || { echo "FAIL: $s is left behind"; status=1; }; done
[ $status -eq 0 ] && echo "PASS: SIGINT ends the campaign with nothing left behind"
exit $status
