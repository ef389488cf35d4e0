"""The GNSS faults of a run show in the NMEA a real parser reads (pynmea2, checksums checked):
- garbage: pynmea2 rejects exactly as many sentences as report.json's gnss_nmea.sentences_damaged,
  one run of lines between the last good sentence timed before the window and the first after it;
- fix_loss: every GGA timed inside its window says quality 0 and every RMC status V, none outside;
- dropout: no sentence is timed inside its window.
Usage: check_nmea_faults.py CAPTURE REPORT_JSON"""
import json
import sys

import pynmea2

capture, report_json = sys.argv[1:3]
report = json.load(open(report_json))
windows = {w["fault"]: (w["opened_s"], w["closed_s"]) for w in report["faults"]}
inside = lambda name, t: windows[name][0] <= t < windows[name][1] - 1e-6
lines = [l for l in open(capture, "rb").read().split(b"\r\n") if l]
parsed = []  # (message or None, seconds after 08:00 UTC or None)
for raw in lines:
    try:
        msg = pynmea2.parse(raw.decode("ascii"), check=True)
    except (UnicodeDecodeError, pynmea2.ParseError, pynmea2.ChecksumError, ValueError, AttributeError):
        parsed.append((None, None))
        continue
    t = getattr(msg, "timestamp", None)
    parsed.append((msg, None if t is None else t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6 - 8 * 3600))
errors = []

rejected = [i for i, (m, _) in enumerate(parsed) if m is None]
damaged = report["gnss_nmea"]["sentences_damaged"]
if damaged == 0 or len(rejected) != damaged:
    errors.append(f"pynmea2 rejected {len(rejected)} sentences, the run damaged {damaged}")
if rejected:
    before = [t for m, t in parsed[: rejected[0]] if m is not None and t is not None]
    after = [t for m, t in parsed[rejected[-1] + 1 :] if m is not None and t is not None]
    if rejected[-1] - rejected[0] + 1 != len(rejected):
        errors.append("the rejected sentences are not one run of lines")
    opened, closed = windows["gnss.garbage"]
    if not before or before[-1] >= opened or not after or after[0] < closed:
        errors.append(f"rejected lines are not inside the garbage window {opened:.2f}-{closed:.2f} s")

timed = [(m, t) for m, t in parsed if m is not None and t is not None]
lost = [(m, t) for m, t in timed if m.sentence_type == "GGA" and int(m.gps_qual) == 0]
void = [(m, t) for m, t in timed if m.sentence_type == "RMC" and m.status == "V"]
in_loss = [t for m, t in timed if m.sentence_type == "GGA" and inside("gnss.fix_loss", t)]
if not in_loss or len(lost) != len(in_loss) or not all(inside("gnss.fix_loss", t) for _, t in lost + void) or len(void) != len(lost):
    errors.append(f"fix_loss: {len(lost)} GGA without a fix and {len(void)} void RMC, {len(in_loss)} GGA inside its window")
in_dropout = [t for _, t in timed if inside("gnss.dropout", t)]
if in_dropout:
    errors.append(f"dropout: {len(in_dropout)} sentences timed inside its window")
if not any(t >= windows["gnss.dropout"][1] for _, t in timed):
    errors.append("dropout: no sentence after its window")
if errors:
    print("FAIL: " + "; ".join(errors))
    sys.exit(1)
print(f"pynmea2 rejected the {len(rejected)} sentences damaged by garbage and parsed the other {len(lines) - len(rejected)}; "
      f"{len(lost)} GGA without a fix inside fix_loss, none inside dropout")
