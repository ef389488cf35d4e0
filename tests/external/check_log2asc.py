"""can-utils' log2asc converts hilbench's wall-time candump log frame for frame: one header,
timestamps relative to the first frame, the right channel, identifier, kind and bytes.
(The simulated-time log starts at 0 s, which log2asc takes for "no start time yet": it then
writes a header before every frame of the first second. Convert the wall-time log.)
Usage: /usr/bin/python3 check_log2asc.py frames.wall.log frames.jsonl"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

log_path, jsonl_path = sys.argv[1:3]
if shutil.which("log2asc") is None:
    print("SKIP: can-utils is not installed")
    sys.exit(77)
expected = [json.loads(line) for line in open(jsonl_path) if line.strip()]
with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "out.asc")
    subprocess.run(["log2asc", "-I", log_path, "-O", out, "b2f", "f2b"], check=True)
    lines = open(out).read().splitlines()
errors = []
headers = sum(1 for l in lines if l.startswith("date "))
if headers != 1:
    errors.append(f"{headers} headers")
frames = [l.split() for l in lines if l[:1] == " " and l.split()[0].replace(".", "").isdigit()]
if len(frames) != len(expected):
    errors.append(f"log2asc wrote {len(frames)} frames, the log has {len(expected)}")
t0 = expected[0]["t_us"]
for i, (f, e) in enumerate(zip(frames, expected)):
    want_chan = "1" if e["channel"] == "b2f" else "2"
    want_id = format(e["id"], "X") + ("x" if e["extended"] else "")
    if abs(float(f[0]) - (e["t_us"] - t0) / 1e6) > 2e-6:
        errors.append(f"frame {i}: time {f[0]}")
    if e["fd"]:  # "t CANFD ch Rx id  brs esi dlc len bytes…"
        ok = f[1] == "CANFD" and f[2] == want_chan and f[4] == want_id and f[5] == ("1" if e["brs"] else "0") \
            and int(f[8]) == e["len"] and "".join(f[9:9 + e["len"]]) == e["data"]
    elif e["rtr"]:  # "t ch id Rx r dlc"
        ok = f[1] == want_chan and f[2] == want_id and f[4] == "r" and int(f[5]) == e["len"]
    else:  # "t ch id Rx d dlc bytes…"
        ok = f[1] == want_chan and f[2] == want_id and f[4] == "d" and int(f[5]) == e["len"] \
            and "".join(f[6:6 + e["len"]]) == e["data"]
    if not ok:
        errors.append(f"frame {i}: {' '.join(f[:8])} … expected {e}")
for e in errors[:20]:
    print(e, file=sys.stderr)
print(f"log2asc: {len(frames)} frames converted, {len(errors)} mismatches")
sys.exit(1 if errors else 0)
