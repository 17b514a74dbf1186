#!/usr/bin/env python3
"""Writes synthetic-flight.tlog, a telemetry log made to the MAVLink spec for what no public real log
at hand has (tests/data/tlog/README.md): a vehicle (system 1, component 1) and a ground station
(system 255, whose SYSTEM_TIME runs on its own boot clock), a 5 Hz circle of 60 s near Zürich on
2024-05-04 from 10:00 UTC, in v1 frames first and v2 frames later (payloads cut after their last
non-zero byte, every fifth one signed), GPS_RAW_INT without a 3-D fix for its first second, an
ATTITUDE per cycle, one frame of an id no dialect defines, one record with a damaged payload (wrong
CRC), 17 bytes of garbage between two records and a last record cut off. Deterministic.

    python3 tests/data/tlog/make_sample.py  (then expected_fixes.py on the result)
"""
import math
import os
import struct

# CRC_EXTRA of the messages written (common.xml, as mavlink_crc_extra.py computes them).
EXTRA = {0: 50, 2: 137, 24: 24, 30: 39, 33: 104}
UTC0 = 1714816800 * 10**6  # 2024-05-04T10:00:00Z
BOOT = UTC0 - 100_000_000 - 345_678  # the vehicle booted 100.345678 s before
GCS_LAG = 41_000  # the ground station logs a message 41 ms after it was sent


def x25(data, crc=0xFFFF):
    for b in data:
        t = (b ^ crc) & 0xFF
        t = (t ^ (t << 4)) & 0xFF
        crc = (crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4)
    return crc & 0xFFFF


class Writer:
    def __init__(self):
        self.out, self.seq = bytearray(), 0

    def frame(self, mid, payload, stamp, v2=False, signed=False, sysid=1, comp=1, extra=None):
        self.seq = (self.seq + 1) & 0xFF
        if v2:
            payload = payload.rstrip(b'\0') or payload[:1]
            head = bytes([0xFD, len(payload), 1 if signed else 0, 0, self.seq, sysid, comp,
                          mid & 0xFF, (mid >> 8) & 0xFF, mid >> 16])
        else:
            head = bytes([0xFE, len(payload), self.seq, sysid, comp, mid])
        crc = x25(head[1:] + payload + bytes([EXTRA[mid] if extra is None else extra]))
        rec = struct.pack('>Q', stamp) + head + payload + struct.pack('<H', crc)
        if signed:
            rec += bytes([7]) + (stamp // 10).to_bytes(6, 'little') + bytes(range(0x40, 0x46))
        self.out += rec
        return len(self.out) - len(rec)


def main():
    w = Writer()
    boot_ms = lambda utc: (utc - BOOT) // 1000
    w.frame(0, struct.pack('<IBBBBB', 0, 2, 3, 81, 4, 3), UTC0 - 500_000 + GCS_LAG)
    # The ground station's own SYSTEM_TIME (its boot clock is not the vehicle's).
    w.frame(2, struct.pack('<QI', UTC0 - 400_000, 5_000_000), UTC0 - 400_000, sysid=255, comp=190)
    t = UTC0 - 300_000
    w.frame(2, struct.pack('<QI', t + 1234, boot_ms(t)), t + GCS_LAG)
    lat0, lon0, r = 47.3769, 8.5417, 0.0008
    for i in range(300):
        utc = UTC0 + i * 200_000
        v2 = i >= 120
        signed = v2 and i % 5 == 0
        a = 2 * math.pi * i / 300
        lat = round((lat0 + r * math.sin(a)) * 1e7)
        lon = round((lon0 + r * math.cos(a) / math.cos(math.radians(lat0))) * 1e7)
        alt = 480_000 + 250 * (i % 40)
        vx, vy = round(-900 * math.sin(a)), round(900 * math.cos(a))
        gpi = struct.pack('<IiiiihhhH', boot_ms(utc), lat, lon, alt, alt - 408_000, vx, vy, 0, 0)
        pos = w.frame(33, gpi, utc + GCS_LAG, v2=v2, signed=signed)
        if i == 150:  # a damaged payload byte: the record's CRC is wrong
            w.out[pos + 8 + 10 + 2] ^= 0x40
        fix = 1 if i < 5 else 3
        gps_time = utc - BOOT if i < 5 else utc + 37  # GPS time is Unix time once it has a fix
        raw = struct.pack('<QiiiHHHHBB', gps_time, lat + 3, lon - 3, alt + 1200, 90, 140, 650,
                          (i * 120) % 36000, fix, 14)
        raw_ext = struct.pack('<iIIIIH', alt + 48_000, 1500, 2500, 300, 0, 0)
        w.frame(24, raw + (raw_ext if v2 else b''), utc + 30_000 + GCS_LAG, v2=v2)
        att = struct.pack('<Iffffff', boot_ms(utc) + 7, 0.01, -0.02, a, 0.0, 0.0, 0.1)
        w.frame(30, att, utc + 50_000 + GCS_LAG, v2=v2)
        if i == 200:
            w.out += bytes([0x13, 0x37, 0xFE, 0x00, 0xFD, 0xFD, 0x01, 0x02, 0x03, 0xFE, 0x09, 0x00, 0x00,
                            0x00, 0xAA, 0x55, 0x00])
        if i == 250:  # an id no dialect defines: passed over unchecked
            w.frame(0xABCDE, bytes([1, 2, 3, 4, 5]), utc + 60_000 + GCS_LAG, v2=True, extra=0)
    w.frame(30, struct.pack('<Iffffff', 0, 0, 0, 0, 0, 0, 0), UTC0 + 60_000_000, v2=True)
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, 'synthetic-flight.tlog'), 'wb') as f:
        f.write(w.out[:-9])  # the last record cut off


if __name__ == '__main__':
    main()
