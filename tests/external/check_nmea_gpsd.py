"""gpsd's TPV reports of the replayed NMEA are the run's GNSS_FIX frames: each report with a fix
(mode 2 or 3) names a time that is a fix's publish time to NMEA's 10 ms, and its position is that
fix's to NMEA's resolution (1e-5 minute); nearly every fix gets a report (gpsd needs a few
sentences to recognise the device).
Usage: check_nmea_gpsd.py TPV_JSON FRAMES_LOG"""
import bisect
import datetime
import json
import sys

from gnss_frames import can_fixes

EPOCH = datetime.datetime(2026, 5, 1, 8, 0, 0, tzinfo=datetime.timezone.utc)  # bench/nmea.hpp's kNmeaEpochUnixS
tpv_json, frames_log = sys.argv[1:3]
fixes = can_fixes(frames_log)
times = [f[0] for f in fixes]
reports, errors = 0, []
for line in open(tpv_json):
    r = json.loads(line)
    if r.get("class") != "TPV" or r.get("mode", 0) < 2 or "time" not in r:
        continue  # gpsd also reports a fix between two sentences, without their time
    reports += 1
    t = (datetime.datetime.fromisoformat(r["time"].replace("Z", "+00:00")) - EPOCH).total_seconds()
    i = bisect.bisect_left(times, t - 0.01)
    if i == len(fixes) or abs(fixes[i][0] - t) > 0.01:
        errors.append(f"TPV at {t:.2f} s has no GNSS_FIX within 10 ms")
        continue
    if max(abs(r["lat"] - fixes[i][1]), abs(r["lon"] - fixes[i][2])) > 2e-7:
        errors.append(f"TPV at {t:.2f} s: ({r['lat']}, {r['lon']}) but GNSS_FIX ({fixes[i][1]}, {fixes[i][2]})")
if reports < 0.9 * len(fixes):
    errors.append(f"{reports} TPV reports with a fix for {len(fixes)} fixes")
if errors:
    print("FAIL: " + "; ".join(errors[:5]))
    sys.exit(1)
print(f"gpsd reported {reports} fixes of {len(fixes)}, each at its GNSS_FIX's time and position")
