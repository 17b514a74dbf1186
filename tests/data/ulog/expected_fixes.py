#!/usr/bin/env python3
"""An independent decoder of the GPS fixes of a PX4 ULog, for tests/core/tst_ulogreader.cpp.

Written from the ULog file format (PX4 user guide, "ULog File Format") with Python's struct module
alone; it shares no code with core/io/ulogparser.cpp. For each .ulg given it writes <name>.fixes.csv:
the fixes Skytrace should read as truth, with the rules of DESIGN §2 — the topic vehicle_gps_position
(else sensor_gps), its lowest instance with a 3-D fix, samples with fix_type >= 3, the time
time_utc_usec (where it is 0: timestamp + the offset time_utc_usec - timestamp of the first 3-D fix that
has one), latitude/longitude in 1e-7 degrees (int32 lat/lon) or degrees (latitude_deg/longitude_deg),
altitude in millimetres (int32 alt) or metres (altitude_msl_m); sorted by time, the first of equal
times kept. Columns: utc_us, lat, lon, alt_m, byte (the offset of the data message).

    python3 tests/data/ulog/expected_fixes.py tests/data/ulog/*.ulg
"""
import struct
import sys

SCALARS = {'int8_t': 'b', 'uint8_t': 'B', 'int16_t': 'h', 'uint16_t': 'H', 'int32_t': 'i',
           'uint32_t': 'I', 'int64_t': 'q', 'uint64_t': 'Q', 'float': 'f', 'double': 'd',
           'bool': '?', 'char': 'c'}


def messages(data):
    assert data[:7] == b'ULog\x01\x12\x35', 'not a ULog'
    pos = 16
    while pos + 3 <= len(data):
        size, kind = struct.unpack_from('<HB', data, pos)
        if pos + 3 + size > len(data):
            return
        yield pos, chr(kind), data[pos + 3:pos + 3 + size]
        pos += 3 + size


def layout(formats, name, prefix=''):
    """[(field name, struct code)] of a format, nested formats and arrays flattened."""
    out = []
    for type_name, count, field in formats[name]:
        for i in (range(count) if count else [None]):
            full = prefix + field + ('' if i is None else '[%d]' % i)
            if type_name in SCALARS:
                out.append((full, SCALARS[type_name]))
            else:
                out += layout(formats, type_name, full + '.')
    return out


def gps_fixes(path):
    data = open(path, 'rb').read()
    formats, subs, samples = {}, {}, {}
    for pos, kind, body in messages(data):
        if kind == 'F':
            name, fields = body.decode('latin1').split(':', 1)
            parsed = []
            for f in filter(None, fields.split(';')):
                type_name, field = f.split(' ')
                count = 0
                if type_name.endswith(']'):
                    type_name, count = type_name[:-1].split('[')
                    count = int(count)
                parsed.append((type_name, count, field))
            formats[name] = parsed
        elif kind == 'A':
            multi_id, msg_id = struct.unpack_from('<BH', body)
            subs[msg_id] = (body[3:].decode('latin1'), multi_id)
        elif kind == 'D':
            msg_id, = struct.unpack_from('<H', body)
            if msg_id in subs:
                samples.setdefault(subs[msg_id], []).append((pos, body[2:]))
    decoded = {}
    for (topic, multi_id), rows in samples.items():
        if topic not in ('vehicle_gps_position', 'sensor_gps'):
            continue
        fields = layout(formats, topic)
        while fields and fields[-1][0].startswith('_padding'):  # not written by PX4
            fields.pop()
        fmt = '<' + ''.join(code for _, code in fields)
        names = [n for n, _ in fields]
        decoded[(topic, multi_id)] = [(pos, dict(zip(names, struct.unpack_from(fmt, raw))))
                                      for pos, raw in rows]
    fixes = lambda rows: [(p, r) for p, r in rows if r['fix_type'] >= 3]
    candidates = sorted(key for key in decoded if fixes(decoded[key]))
    candidates.sort(key=lambda k: (k[0] != 'vehicle_gps_position', k[1]))
    topic = candidates[0]
    rows = fixes(decoded[topic])
    anchor = next(r for _, r in rows if r['time_utc_usec'] != 0)
    offset = anchor['time_utc_usec'] - anchor['timestamp']
    out = []
    for pos, r in rows:
        utc = r['time_utc_usec'] or r['timestamp'] + offset
        if 'latitude_deg' in r:
            out.append((utc, repr(r['latitude_deg']), repr(r['longitude_deg']), repr(r['altitude_msl_m']), pos))
        else:
            out.append((utc, '%.7f' % (r['lat'] * 1e-7), '%.7f' % (r['lon'] * 1e-7), '%.3f' % (r['alt'] / 1000), pos))
    out.sort(key=lambda f: f[0])  # stable: equal times keep file order
    kept = [f for i, f in enumerate(out) if i == 0 or f[0] != out[i - 1][0]]
    return topic, kept


for path in sys.argv[1:]:
    topic, fixes = gps_fixes(path)
    with open(path[:-len('.ulg')] + '.fixes.csv', 'w') as out:
        out.write('# %s instance %d: %d fixes (expected_fixes.py)\n' % (topic[0], topic[1], len(fixes)))
        out.write('utc_us,lat,lon,alt_m,byte\n')
        for f in fixes:
            out.write('%d,%s,%s,%s,%d\n' % f)
