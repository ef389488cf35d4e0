"""hilbench's Vector ASC (hil_dbc synth's frames.asc: classic, 29-bit, remote and CAN FD frames)
read by python-can's ASCReader is frame for frame what frames.jsonl says was written, and its
lines are can-utils' log2asc's own conversion of the same frames (frames.wall.log), field for
field: the header's date, channel, identifier, kind, length and bytes (log2asc marks every frame
Rx and times it from the first frame; hilbench from simulated 0, bench-sent frames Tx).
Usage: /usr/bin/python3 check_asc.py frames.asc frames.jsonl frames.wall.log"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

asc_path, jsonl_path, wall_path = sys.argv[1:4]
try:
    import can
except ImportError:
    print("SKIP: python3-can is not installed")
    sys.exit(77)
if shutil.which("log2asc") is None:
    print("SKIP: can-utils is not installed")
    sys.exit(77)
expected = [json.loads(line) for line in open(jsonl_path) if line.strip()]
errors = []
read = list(can.ASCReader(asc_path))
if len(read) != len(expected):
    errors.append(f"python-can read {len(read)} frames, {len(expected)} were written")
for i, (m, e) in enumerate(zip(read, expected)):
    want = (e["t_us"] / 1e6, 0 if e["channel"] == "b2f" else 1, e["id"], e["extended"], e["fd"], e["fd"] and e["brs"], e["rtr"],
            e["len"], "" if e["rtr"] else e["data"].lower(), e["channel"] == "f2b")
    # python-can takes a CANFD line of length 0 for a remote frame (CAN FD has none): its reading.
    remote = m.is_remote_frame and not (m.is_fd and m.dlc == 0)
    got = (m.timestamp, m.channel, m.arbitration_id, m.is_extended_id, m.is_fd, m.bitrate_switch, remote,
           m.dlc, "" if m.is_remote_frame else m.data.hex(), m.is_rx)
    if abs(got[0] - want[0]) > 1e-9 or got[1:] != want[1:]:
        errors.append(f"frame {i}: python-can read {got}, written {want}")
        if len(errors) > 10:
            break

with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "log2asc.asc")
    subprocess.run(["log2asc", "-I", wall_path, "-O", out, "b2f", "f2b"], check=True)
    theirs = open(out).read().splitlines()
ours = open(asc_path).read().splitlines()
if ours[0] != theirs[0]:
    errors.append(f"header: ours '{ours[0]}', log2asc's '{theirs[0]}'")


def fields(line):
    """A frame line without its time and direction (and an FD line's 8 trailing timing fields)."""
    f = line.split()
    if f[1] == "CANFD":
        return [f[1], f[2]] + f[4:-8]
    return [f[1], f[2]] + f[4:]


frames = lambda lines: [fields(l) for l in lines if l[:1] == " " and l.split()[0].replace(".", "").isdigit()]
for i, (a, b) in enumerate(zip(frames(ours), frames(theirs))):
    if a != b:
        errors.append(f"frame {i}: ours {a}, log2asc's {b}")
        break
if len(frames(ours)) != len(frames(theirs)):
    errors.append(f"{len(frames(ours))} frame lines, log2asc wrote {len(frames(theirs))}")
if errors:
    print("\n".join(["FAIL:"] + errors[:12]))
    sys.exit(1)
print(f"python-can {can.__version__} reads {len(read)} frames of hilbench's ASC as written; log2asc writes the same lines")
