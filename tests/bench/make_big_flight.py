#!/usr/bin/env python3
"""Writes the very long flight of issue #14's scale check into a folder: a truth CSV of N rows at
10 Hz in the demo's format (ISO UTC time, lat, lon, alt: ~56 bytes a row, so the default 17.9 M
rows make ~1 GB), RF estimates at 1 Hz (truth + 5 m noise, 2 % glitches 300 m off), the demo's four
sensors and a project with a few long segments. A racetrack over the demo field: 30 s straight legs
at 10 m/s joined by 12 s half turns.

    tests/bench/make_big_flight.py OUT_DIR [ROWS]
    /usr/bin/time -v build/app/skytrace --headless OUT_DIR/big.skytrace.json --out OUT_DIR/report --timings

Not a test: the file is too large to write in one. Deterministic (fixed seed)."""

import json
import math
import os
import random
import sys
from datetime import datetime, timedelta, timezone

LAT0, LON0 = 35.7700, -78.6570
M_PER_DEG_LAT = 111_000.0
M_PER_DEG_LON = 111_000.0 * math.cos(math.radians(LAT0))
SENSORS = [("RF1", 35.76873817, -78.65893766, 96.50), ("RF2", 35.76887337, -78.65539451, 97.80),
           ("RF3", 35.77183025, -78.65534337, 95.20), ("RF4", 35.77168431, -78.65899101, 96.10)]


def position(t):
    """Racetrack: leg east (30 s), half turn (12 s), leg west, half turn; radius from 10 m/s."""
    speed, leg, turn = 10.0, 30.0, 12.0
    radius = speed * turn / math.pi
    lap = 2 * (leg + turn)
    u = t % lap
    if u < leg:
        return -150 + speed * u, -radius
    u -= leg
    if u < turn:
        a = -math.pi / 2 + math.pi * u / turn
        return 150 + radius * math.cos(a), radius * math.sin(a)
    u -= turn
    if u < leg:
        return 150 - speed * u, radius
    u -= leg
    a = math.pi / 2 + math.pi * u / turn
    return -150 + radius * math.cos(a), radius * math.sin(a)


def main():
    out = sys.argv[1]
    rows = int(sys.argv[2]) if len(sys.argv) > 2 else 17_900_000
    os.makedirs(out, exist_ok=True)
    start = datetime(2024, 5, 14, 14, 0, 0, tzinfo=timezone.utc)
    rng = random.Random(14)
    base = start.timestamp()
    with open(os.path.join(out, "truth.csv"), "w", buffering=1 << 20) as truth, \
         open(os.path.join(out, "estimates.csv"), "w", buffering=1 << 20) as est:
        truth.write("time,lat,lon,alt\n")
        est.write("time,lat,lon,sigma_m\n")
        day = None
        prefix = ""
        for i in range(rows):
            t = i / 10.0
            seconds = int(base) + i // 10
            if day != seconds // 60:  # the date-time prefix changes once a minute
                day = seconds // 60
                prefix = datetime.fromtimestamp(day * 60, timezone.utc).strftime("%Y-%m-%dT%H:%M:")
            stamp = "%s%02d.%d00Z" % (prefix, seconds % 60, i % 10)
            x, y = position(t)
            lat, lon = LAT0 + y / M_PER_DEG_LAT, LON0 + x / M_PER_DEG_LON
            truth.write("%s,%.8f,%.8f,%.2f\n" % (stamp, lat, lon, 60.0 + 0.5 * math.sin(t / 7)))
            if i % 10 == 0:
                glitch = rng.random() < 0.02
                s = 300.0 if glitch else 5.0
                ex, ey = x + rng.gauss(0, s), y + rng.gauss(0, s)
                est.write("%s,%.8f,%.8f,5.00\n"
                          % (stamp, LAT0 + ey / M_PER_DEG_LAT, LON0 + ex / M_PER_DEG_LON))
    with open(os.path.join(out, "sensors.csv"), "w") as f:
        f.write("name,lat,lon,alt\n")
        for name, lat, lon, alt in SENSORS:
            f.write("%s,%.8f,%.8f,%.2f\n" % (name, lat, lon, alt))
    duration = (rows - 1) / 10.0
    n = 12
    segments = [{"name": "S%d" % (k + 1), "model": ["CV", "CT", "CA"][k % 3],
                 "start_s": round(duration * k / n, 1),
                 "end_s": round(duration * (k + 1) / n - 0.1, 1)} for k in range(n)]
    project = {
        "skytrace": 1,
        "truth": {"path": "truth.csv"},
        "estimates": {"path": "estimates.csv"},
        "sensors": {"path": "sensors.csv"},
        "frame": {"type": "enu", "origin": "sensors"},
        "alignment": {"mode": "interpolate", "offset_s": 0, "tolerance_s": 0.05, "max_gap_s": 0.5},
        "cleaning": {"max_error_m": 60},
        "segments": segments,
    }
    with open(os.path.join(out, "big.skytrace.json"), "w") as f:
        json.dump(project, f, indent=2)


if __name__ == "__main__":
    main()
