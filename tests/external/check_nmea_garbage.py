"""pynmea2 (checksums checked) rejects the damaged sentences of a gnss garbage window and no
other: as many as report.json's gnss_nmea.sentences_damaged, each between the last sentence
whose time is before the window and the first whose time is after it.
Usage: check_nmea_garbage.py CAPTURE REPORT_JSON"""
import json
import sys

import pynmea2

capture, report_json = sys.argv[1:3]
report = json.load(open(report_json))
window = next(w for w in report["faults"] if w["fault"] == "gnss.garbage")
opened, closed = window["opened_s"], window["closed_s"]
lines = [l for l in open(capture, "rb").read().split(b"\r\n") if l]
verdicts = []  # (accepted, seconds after 08:00 UTC or None)
for raw in lines:
    try:
        msg = pynmea2.parse(raw.decode("ascii"), check=True)
        t = getattr(msg, "timestamp", None)
        verdicts.append((True, None if t is None else t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6 - 8 * 3600))
    except (UnicodeDecodeError, pynmea2.ParseError, pynmea2.ChecksumError, ValueError, AttributeError):
        verdicts.append((False, None))
rejected = [i for i, (ok, _) in enumerate(verdicts) if not ok]
errors = []
damaged = report["gnss_nmea"]["sentences_damaged"]
if damaged == 0 or len(rejected) != damaged:
    errors.append(f"pynmea2 rejected {len(rejected)} sentences, the run damaged {damaged}")
if rejected:
    before = [t for ok, t in verdicts[: rejected[0]] if ok and t is not None]
    after = [t for ok, t in verdicts[rejected[-1] + 1 :] if ok and t is not None]
    if rejected[-1] - rejected[0] + 1 != len(rejected):
        errors.append("the rejected sentences are not one run of lines")
    if not before or before[-1] >= opened or not after or after[0] < closed:
        errors.append(f"rejected lines are not inside the window {opened:.2f}-{closed:.2f} s "
                      f"(last time before {before[-1:]} , first after {after[:1]})")
if errors:
    print("FAIL: " + "; ".join(errors))
    sys.exit(1)
print(f"pynmea2 rejected the {len(rejected)} sentences damaged in {opened:.1f}-{closed:.1f} s and parsed the other "
      f"{len(lines) - len(rejected)}")
