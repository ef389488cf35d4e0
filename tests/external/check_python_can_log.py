"""Reads hilbench's candump log with python-can and compares every frame with what hilbench
wrote (frames.jsonl). Usage: /usr/bin/python3 check_python_can_log.py frames.log frames.jsonl"""
import json
import sys

import can

log_path, jsonl_path = sys.argv[1:3]
expected = [json.loads(line) for line in open(jsonl_path) if line.strip()]
got = list(can.LogReader(log_path))
errors = []
if len(got) != len(expected):
    errors.append(f"python-can read {len(got)} frames, hilbench wrote {len(expected)}")
for i, (m, e) in enumerate(zip(got, expected)):
    if m.arbitration_id != e["id"] or m.is_extended_id != e["extended"]:
        errors.append(f"frame {i}: id {m.arbitration_id:#x} ext={m.is_extended_id}, expected {e['id']:#x}")
    if m.is_fd != e["fd"] or m.bitrate_switch != e["brs"] or m.is_remote_frame != e["rtr"]:
        errors.append(f"frame {i}: fd={m.is_fd} brs={m.bitrate_switch} rtr={m.is_remote_frame}, expected {e}")
    if m.dlc != e["len"]:
        errors.append(f"frame {i}: length {m.dlc} expected {e['len']}")
    if not m.is_remote_frame and m.data.hex().upper() != e["data"]:
        errors.append(f"frame {i}: data {m.data.hex()} expected {e['data']}")
    if abs(m.timestamp - e["t_us"] / 1e6) > 1e-7:
        errors.append(f"frame {i}: timestamp {m.timestamp} expected {e['t_us'] / 1e6}")
    if m.channel != e["channel"]:
        errors.append(f"frame {i}: channel {m.channel} expected {e['channel']}")
for e in errors[:20]:
    print(e, file=sys.stderr)
print(f"python-can {can.__version__}: {len(got)} frames read, {len(errors)} mismatches")
sys.exit(1 if errors or not got else 0)
