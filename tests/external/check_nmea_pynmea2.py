"""pynmea2 parses every sentence the bench wrote, each with a valid checksum, and the GGA positions
are the GNSS_FIX frames of the same run, in order, to NMEA's resolution (1e-5 minute, about 2 cm).
Usage: check_nmea_pynmea2.py CAPTURE FRAMES_LOG REPORT_JSON"""
import json
import sys

import pynmea2

from gnss_frames import can_fixes

capture, frames_log, report_json = sys.argv[1:4]

text = open(capture, "rb").read().decode("ascii")
lines = [l for l in text.split("\r\n") if l]
kinds, ggas = {}, []
for l in lines:
    msg = pynmea2.parse(l, check=True)  # raises on a bad checksum or a malformed field
    kinds[msg.sentence_type] = kinds.get(msg.sentence_type, 0) + 1
    if msg.sentence_type == "GGA":
        ggas.append((msg.latitude, msg.longitude, int(msg.gps_qual), int(msg.num_sats)))
report = json.load(open(report_json))["gnss_nmea"]
fixes = can_fixes(frames_log)
errors = []
if report["sentences_dropped"] != 0:
    errors.append(f"{report['sentences_dropped']} sentences dropped")
if len(lines) != report["sentences_written"]:
    errors.append(f"read {len(lines)} sentences, the bench wrote {report['sentences_written']}")
if not (kinds.get("GGA") == kinds.get("RMC") == kinds.get("VTG") == len(fixes)):
    errors.append(f"sentences {kinds} for {len(fixes)} GNSS_FIX frames")
worst = max((max(abs(g[0] - f[1]), abs(g[1] - f[2])) for g, f in zip(ggas, fixes)), default=0.0)
if worst > 2e-7:
    errors.append(f"a GGA position is {worst:.2e} deg from its GNSS_FIX")
if errors:
    print("FAIL: " + "; ".join(errors))
    sys.exit(1)
print(f"pynmea2 parsed {len(lines)} sentences ({kinds}) for {len(fixes)} fixes; GGA within {worst:.1e} deg of GNSS_FIX")
