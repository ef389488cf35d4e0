"""The GNSS_FIX frames a run sent to its firmware, from its frames.log: what the NMEA checks
compare their consumers' readings with."""

GNSS_FIX = 0x180


def can_fixes(path):
    """(t_s, lat_deg, lon_deg) of every GNSS_FIX in frames.log, in order: signed 32-bit
    little-endian, 1e-7 deg (robot.dbc)."""
    out = []
    for line in open(path):
        parts = line.split()
        if len(parts) < 3 or "#" not in parts[2]:
            continue
        ident, data = parts[2].split("#", 1)
        if int(ident, 16) != GNSS_FIX:
            continue
        raw = bytes.fromhex(data)
        lat = int.from_bytes(raw[0:4], "little", signed=True) * 1e-7
        lon = int.from_bytes(raw[4:8], "little", signed=True) * 1e-7
        out.append((float(parts[0].strip("()")), lat, lon))
    return out
