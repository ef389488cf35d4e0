#!/usr/bin/env bash
# Inside the vcan VM: a smoke run with the host firmware process attached over socketcan://vcan0,
# while candump records the bus; the frames the bench logged must be exactly those on the bus
# (less SYNC, STEP_DONE and TIME_MARK, which the bench's frames.log leaves out), in the same order
# once each stop's inputs are put in the publish-time order their marks give (latched delivery
# sends a stop's own group first, unmarked, and each earlier group after its TIME_MARK).
set -u
build=$1
out=$(mktemp -d)
# A large receive buffer (SO_RCVBUFFORCE as root): on a loaded host the VM's candump falls
# behind the bench, and the kernel would drop what its default 208 KiB buffer cannot hold.
# -d: candump says when the kernel dropped frames for it anyway; that capture then cannot judge
# the bench (a lost frame is the capture's, not the bench's), and the test skips saying so.
candump -L -d -r 33554432 vcan0 > "$out/candump.log" &
dump=$!
sleep 0.5
"$build/tools/hilbench" run bench/scenarios/smoke.yaml --duration "15 s" --quiet --out "$out/run" \
  --firmware "exec:$build/firmware/targets/host/hil_fw_host" --link socketcan://vcan0
rc=$?
sleep 0.5
kill "$dump"
wait "$dump" 2>/dev/null
if grep -q "DROPCOUNT" "$out/candump.log"; then
  echo "SKIP: candump's socket dropped frames on this loaded machine ($(grep DROPCOUNT "$out/candump.log" | tail -1)): the capture cannot judge the bench"
  exit 77
fi
python3 - "$out" "$rc" <<'PY'
import json, sys
out, rc = sys.argv[1], int(sys.argv[2])
r = json.load(open(f"{out}/run/report.json"))
assert r["verdict"] in ("pass", "fail"), f"verdict {r['verdict']}: {r['reason']}"
ok = {c["name"]: c["passed"] for c in r["checks"]}
# The reference firmware declares latched delivery: over the bus too, the bench then stops only at its wake-ups.
assert r["lockstep"]["delivery"].startswith("latched"), f"delivery: {r['lockstep']['delivery']}"
for name in ("commands", "cycles", "latency", "protocol"):
    assert ok[name], f"check {name} failed over SocketCAN: {[c for c in r['checks'] if c['name'] == name]}"
log_lines = [l.split() for l in open(f"{out}/run/frames.log") if l.strip()]
logged = [l[2] for l in log_lines]
to_firmware = {l[2].split("#")[0] for l in log_lines if l[1] == "b2f"}
def stamp(data):  # SYNC's and TIME_MARK's 40-bit time, µs, little-endian
    return int.from_bytes(bytes.fromhex(data), "little")
bus, stop, mark = [], [], None  # the inputs of the stop so far, with their mark's time (None: unmarked)
for f in (l.split()[2] for l in open(f"{out}/candump.log") if l.strip()):
    can_id, data = f.split("#")
    if can_id == "013":    # TIME_MARK: the frames that follow were published at its time
        mark = stamp(data)
    elif can_id == "010":  # SYNC: the stop's inputs, unmarked ones at its own time, in time order
        t = stamp(data)
        bus += [g for _, g in sorted(stop, key=lambda m: t if m[0] is None else m[0])]
        stop, mark = [], None
    elif can_id == "012":  # STEP_DONE
        pass
    elif can_id in to_firmware:
        stop.append((mark, f))
    else:
        bus.append(f)
assert len(logged) > 10000, f"only {len(logged)} frames logged"
assert logged == bus, f"frames.log and candump differ: {len(logged)} vs {len(bus)} frames; first difference at " + \
    str(next(i for i, (a, b) in enumerate(zip(logged + [None], bus + [None])) if a != b))
print(f"socketcan end to end ({r['lockstep']['delivery']}, {r['lockstep_stops']} stops): {len(logged)} frames on vcan0, identical in frames.log and candump; checks "
      f"commands, cycles, latency, protocol passed; bench exit {rc} ({r['reason']})")
PY
