#!/usr/bin/env python3
"""Writes the AERPAW fixtures of tests/data/aerpaw/ from the shared real DJI flight
(tests/data/flights/dji-air2s-airdata.csv, a copy of ../shared/data/flights/), in the formats of the
AERPAW dataset (issue #26): a UAV vehicle log in US Eastern local time and a Keysight N6854A
geolocation CSV in UTC. Run from anywhere; the output is deterministic (fixed seed), so running it
again rewrites the committed files byte for byte.

    python3 tests/data/aerpaw/make_fixtures.py

The AirData times are made as Skytrace's DJI preset makes them (DESIGN §2): datetime(utc) of the
first row with a GPS fix + (time(millisecond) − that row's time(millisecond)), so every fix below
is at the instant Skytrace gives the same AirData row.
"""
import csv
import math
import random
from datetime import datetime, timedelta, timezone
from pathlib import Path
from zoneinfo import ZoneInfo

HERE = Path(__file__).resolve().parent
AIRDATA = HERE.parent / 'flights' / 'dji-air2s-airdata.csv'
EASTERN = ZoneInfo('America/New_York')  # the testbed's zone (Raleigh, NC)
FEET = 0.3048
MPH = 0.44704
VEHICLE_EVERY = 10  # every 10th AirData fix (10 Hz → 1 Hz)
KEYSIGHT_EVERY = 20  # an estimate every 2 s
CEP_PER_SIGMA = math.sqrt(2.0 * math.log(2.0))  # 1.1774: CEP of a circular Gaussian
SENSORS = ['LW1', 'LW2', 'CC1', 'CC2']


def airdata_fixes():
    """The AirData rows with a GPS fix, each with its UTC instant (datetime, tz-aware)."""
    with open(AIRDATA, newline='') as f:
        rows = list(csv.DictReader(f))
    fixes = [r for r in rows if not (float(r['latitude']) == 0.0 and float(r['longitude']) == 0.0)]
    anchor = fixes[0]
    anchor_utc = datetime.strptime(anchor['datetime(utc)'], '%Y-%m-%d %H:%M:%S').replace(tzinfo=timezone.utc)
    anchor_ms = int(anchor['time(millisecond)'])
    seen = set()
    out = []
    for r in fixes:
        ms = int(r['time(millisecond)'])
        if ms in seen:  # Skytrace keeps the first of equal times
            continue
        seen.add(ms)
        out.append((anchor_utc + timedelta(milliseconds=ms - anchor_ms), r))
    return out


def vehicle_log(fixes):
    """sample, lon, lat (7 decimals, as the testbed writes them), alt (m), "(roll,pitch,yaw)", "(vx,vy,vz)",
    battery, local time, GPS level, satellites; no header."""
    lines = []
    for n, (utc, r) in enumerate(fixes[::VEHICLE_EVERY], start=1):
        local = utc.astimezone(EASTERN).strftime('%Y-%m-%d %H:%M:%S.%f')
        attitude = '"({:.1f},{:.1f},{:.1f})"'.format(float(r[' roll(degrees)']), float(r[' pitch(degrees)']),
                                                  float(r[' compass_heading(degrees)']))
        velocity = '"({:.3f},{:.3f},{:.3f})"'.format(float(r[' xSpeed(mph)']) * MPH, float(r[' ySpeed(mph)']) * MPH,
                                                  float(r[' zSpeed(mph)']) * MPH)
        lines.append('{},{:.7f},{:.7f},{:.3f},{},{},{},{},{},{}'.format(
            n, float(r['longitude']), float(r['latitude']), float(r['height_above_takeoff(feet)']) * FEET, attitude, velocity,
            r['battery_percent'], local, r['gpslevel'], r['satellites']))
    return '\n'.join(lines) + '\n'


def keysight(fixes):
    """The N6854A geolocation export: positions of the flight with Gaussian errors of σ = CEP / 1.1774."""
    rng = random.Random(26)
    header = ('Meas ID,Algorithm,Center Frequency,Sample Rate,Num Samples,Latitude,Longitude,Elevation,RHO,CEP,'
              'Total Sensors,Valid Sensors,Overloaded Sensors,Sensor Names,Time,Comment')
    lines = [header]
    metres_per_deg_lat = 111_320.0
    for n, (utc, r) in enumerate(fixes[5::KEYSIGHT_EVERY], start=1):
        valid = 4 if rng.random() < 0.7 else 3
        cep = round(rng.uniform(4.0, 12.0) * (1.4 if valid == 3 else 1.0), 2)
        sigma = cep / CEP_PER_SIGMA
        lat = float(r['latitude'])
        lon = float(r['longitude'])
        north, east = rng.gauss(0.0, sigma), rng.gauss(0.0, sigma)
        lat_est = lat + north / metres_per_deg_lat
        lon_est = lon + east / (metres_per_deg_lat * math.cos(math.radians(lat)))
        names = SENSORS if valid == 4 else rng.sample(SENSORS, 3)
        time = utc.strftime('%Y-%m-%d %H:%M:%S.') + '{:03d}'.format(utc.microsecond // 1000)
        lines.append('{},TDOA,2440000000,56000000,65536,{:.7f},{:.7f},{:.1f},{:.3f},{},4,{},0,"{}",{},'.format(
            1000 + n, lat_est, lon_est, float(r['altitude_above_seaLevel(feet)']) * FEET, rng.uniform(0.6, 0.99),
            cep, valid, ','.join(names), time))
    return '\n'.join(lines) + '\n'


def main():
    fixes = airdata_fixes()
    (HERE / 'air2s_vehicleOut.txt').write_text(vehicle_log(fixes))
    (HERE / 'AADM_air2s.csv').write_text(keysight(fixes))


if __name__ == '__main__':
    main()
