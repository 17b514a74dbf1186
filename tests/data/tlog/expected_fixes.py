#!/usr/bin/env python3
"""An independent decoder of the position fixes of a MAVLink telemetry log, for
tests/core/tst_tlogreader.cpp.

Written from the MAVLink serialisation spec and the three messages' definitions in common.xml (below)
with Python's struct module alone; it shares no code with core/io/tlogparser.cpp and frames the file
differently: it looks at every byte offset for an 8-byte big-endian timestamp followed by a v1 or v2
frame of SYSTEM_TIME, GPS_RAW_INT or GLOBAL_POSITION_INT whose CRC (X.25 with the CRC_EXTRA it computes
from the field list) is right, and ignores everything else. For each .tlog given it writes
<name>.global_position_int.fixes.csv and <name>.gps_raw_int.fixes.csv: the fixes Skytrace should read
(DESIGN §2) from the lowest (system, component) sending the message —
  GLOBAL_POSITION_INT with lat or lon not 0, UTC = time_boot_ms + (time_unix_usec - time_boot_ms) of the
    first SYSTEM_TIME of that system with a Unix time (>= 2000-01-01), else the record timestamp;
  GPS_RAW_INT with fix_type >= 3, UTC = time_usec when it is a Unix time, else as above;
sorted by time, the first of equal times kept. Columns: utc_us, lat_e7, lon_e7, alt_mm, byte (the
offset of the record).

    python3 tests/data/tlog/expected_fixes.py tests/data/tlog/*.tlog
"""
import struct
import sys

# common.xml, base fields (extensions are not part of CRC_EXTRA).
MESSAGES = {
    2: ('SYSTEM_TIME', [('uint64_t', 'time_unix_usec'), ('uint32_t', 'time_boot_ms')]),
    24: ('GPS_RAW_INT', [('uint64_t', 'time_usec'), ('uint8_t', 'fix_type'), ('int32_t', 'lat'),
                         ('int32_t', 'lon'), ('int32_t', 'alt'), ('uint16_t', 'eph'), ('uint16_t', 'epv'),
                         ('uint16_t', 'vel'), ('uint16_t', 'cog'), ('uint8_t', 'satellites_visible')]),
    33: ('GLOBAL_POSITION_INT', [('uint32_t', 'time_boot_ms'), ('int32_t', 'lat'), ('int32_t', 'lon'),
                                 ('int32_t', 'alt'), ('int32_t', 'relative_alt'), ('int16_t', 'vx'),
                                 ('int16_t', 'vy'), ('int16_t', 'vz'), ('uint16_t', 'hdg')]),
}
STRUCT = {'uint64_t': 'Q', 'uint32_t': 'I', 'int32_t': 'i', 'uint16_t': 'H', 'int16_t': 'h', 'uint8_t': 'B'}
UNIX_MIN = 946684800 * 10**6


def x25(data, crc=0xFFFF):
    for b in data:
        t = (b ^ crc) & 0xFF
        t = (t ^ (t << 4)) & 0xFF
        crc = (crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4)
    return crc & 0xFFFF


def layout(fields):
    wire = sorted(fields, key=lambda f: -struct.calcsize(STRUCT[f[0]]))  # sorted() is stable
    seed = b''.join((t + ' ' + n + ' ').encode() for t, n in wire)
    return wire, '<' + ''.join(STRUCT[t] for t, _ in wire), seed


DECODE = {}
for mid, (name, fields) in MESSAGES.items():
    wire, fmt, seed = layout(fields)
    crc = x25((name + ' ').encode() + seed)
    DECODE[mid] = (name, [n for _, n in wire], fmt, (crc & 0xFF) ^ (crc >> 8))


def messages(data):
    pos = 0
    while pos + 8 + 8 <= len(data):
        stamp = struct.unpack('>Q', data[pos:pos + 8])[0]
        f = data[pos + 8:]
        found = None
        if f[0] == 0xFE and len(f) >= 8:
            n, sysid, comp, mid, head, sig = f[1], f[3], f[4], f[5], 6, 0
            found = (n, sysid, comp, mid, head, sig)
        elif f[0] == 0xFD and len(f) >= 12 and f[2] in (0, 1):
            n, sysid, comp = f[1], f[5], f[6]
            mid = f[7] | f[8] << 8 | f[9] << 16
            found = (n, sysid, comp, mid, 10, 13 if f[2] else 0)
        if found and found[3] in DECODE and len(f) >= found[4] + found[0] + 2:
            n, sysid, comp, mid, head, sig = found
            name, names, fmt, extra = DECODE[mid]
            crc = struct.unpack('<H', f[head + n:head + n + 2])[0]
            if x25(f[1:head + n] + bytes([extra])) == crc:
                size = struct.calcsize(fmt)
                payload = (f[head:head + n] + bytes(size))[:size]  # zero-extend a truncated v2 payload
                yield pos, stamp, sysid, comp, name, dict(zip(names, struct.unpack(fmt, payload)))
                pos += 8 + head + n + 2 + sig
                continue
        pos += 1


def fixes(path):
    data = open(path, 'rb').read()
    by_sender, anchors = {}, {}
    for pos, stamp, sysid, comp, name, m in messages(data):
        if name == 'SYSTEM_TIME':
            if (sysid, comp) not in anchors and m['time_unix_usec'] >= UNIX_MIN:
                anchors[(sysid, comp)] = m['time_unix_usec'] - m['time_boot_ms'] * 1000
            continue
        by_sender.setdefault(name, {}).setdefault((sysid, comp), []).append((pos, stamp, m))
    out = {}
    for name in ('GLOBAL_POSITION_INT', 'GPS_RAW_INT'):
        rows = []
        for sender in sorted(by_sender.get(name, {})):
            msgs = by_sender[name][sender]
            ok = [x for x in msgs if (x[2]['fix_type'] >= 3 if name == 'GPS_RAW_INT'
                                      else x[2]['lat'] != 0 or x[2]['lon'] != 0)]
            if not ok:
                continue
            anchor = anchors.get(sender)
            if anchor is None:
                same = sorted(k for k in anchors if k[0] == sender[0])
                anchor = anchors[same[0]] if same else None
            for pos, stamp, m in ok:
                boot = m['time_usec'] if name == 'GPS_RAW_INT' else m['time_boot_ms'] * 1000
                if name == 'GPS_RAW_INT' and boot >= UNIX_MIN:
                    t = boot
                elif anchor is not None:
                    t = boot + anchor
                else:
                    t = stamp
                rows.append((t, m['lat'], m['lon'], m['alt'], pos))
            break
        rows.sort(key=lambda r: r[0])
        kept, last = [], None
        for r in rows:
            if r[0] != last:
                kept.append(r)
            last = r[0]
        out[name] = kept
    return out


def main():
    for path in sys.argv[1:]:
        for name, rows in fixes(path).items():
            with open(path[:-len('.tlog')] + '.' + name.lower() + '.fixes.csv', 'w') as f:
                f.write('# %s fixes of %s, by tests/data/tlog/expected_fixes.py\n' % (name, path.split('/')[-1]))
                f.write('utc_us,lat_e7,lon_e7,alt_mm,byte\n')
                for r in rows:
                    f.write('%d,%d,%d,%d,%d\n' % r)


if __name__ == '__main__':
    main()
