#!/usr/bin/env python3
"""An independent decoder of the GPS fixes of an ArduPilot DataFlash log, for
tests/core/tst_dataflashreader.cpp.

Written from the DataFlash format (ArduPilot's LogStructure.h: 0xA3 0x95, a type byte, the fields of
the type's FMT message) with Python's struct module alone; it shares no code with
core/io/dataflashparser.cpp. For each .bin given it writes <name>.fixes.csv: the fixes Skytrace should
read as truth (DESIGN §2) — the GPS messages (instance 0, or GPS without an instance column) with
Status >= 3, UTC = 1980-01-06 + GWk weeks + GMS ms - the GPS-UTC leap seconds (18 since 2017), Lat/Lng
in 1e-7 degrees, Alt in centimetres; sorted by time, the first of equal times kept. Columns: utc_us,
lat, lon, alt_m, byte (the offset of the message).

    python3 tests/data/dataflash/expected_fixes.py tests/data/dataflash/*.bin
"""
import calendar
import struct
import sys

CODES = {'a': '64s', 'b': 'b', 'B': 'B', 'h': 'h', 'H': 'H', 'i': 'i', 'I': 'I', 'f': 'f', 'd': 'd',
         'n': '4s', 'N': '16s', 'Z': '64s', 'c': 'h', 'C': 'H', 'e': 'i', 'E': 'I', 'L': 'i', 'M': 'B',
         'q': 'q', 'Q': 'Q', 'g': 'e'}
LEAPS = [(1981, 7), (1982, 7), (1983, 7), (1985, 7), (1988, 1), (1990, 1), (1991, 1), (1992, 7),
         (1993, 7), (1994, 7), (1996, 1), (1997, 7), (1999, 1), (2006, 1), (2009, 1), (2012, 7),
         (2015, 7), (2017, 1)]


def utc_us(week, ms):
    gps = calendar.timegm((1980, 1, 6, 0, 0, 0)) * 10**6 + week * 604800 * 10**6 + ms * 1000
    leap = 0
    for n, (year, month) in enumerate(LEAPS, 1):
        if gps - n * 10**6 >= calendar.timegm((year, month, 1, 0, 0, 0)) * 10**6:
            leap = n
    return gps - leap * 10**6


def gps_fixes(path):
    data = open(path, 'rb').read()
    formats = {128: ('FMT', 89, '<BB4s16s64s', ['Type', 'Length', 'Name', 'Format', 'Columns'])}
    pos, fixes = 0, []
    while pos + 3 <= len(data):
        if data[pos] != 0xA3 or data[pos + 1] != 0x95 or data[pos + 2] not in formats:
            pos += 1
            continue
        name, length, fmt, columns = formats[data[pos + 2]]
        if pos + length > len(data):
            break
        values = dict(zip(columns, struct.unpack_from(fmt, data, pos + 3)))
        if name == 'FMT':
            codes = values['Format'].rstrip(b'\0').decode()
            formats[values['Type']] = (values['Name'].rstrip(b'\0').decode(), values['Length'],
                                       '<' + ''.join(CODES[c] for c in codes),
                                       values['Columns'].rstrip(b'\0').decode().split(','))
        elif name == 'GPS' and values.get('I', 0) == 0 and values['Status'] >= 3:
            fixes.append((utc_us(values['GWk'], values['GMS']), '%.7f' % (values['Lat'] * 1e-7),
                          '%.7f' % (values['Lng'] * 1e-7), '%.2f' % (values['Alt'] * 0.01), pos))
        pos += length
    fixes.sort(key=lambda f: f[0])
    return [f for i, f in enumerate(fixes) if i == 0 or f[0] != fixes[i - 1][0]]


for path in sys.argv[1:]:
    fixes = gps_fixes(path)
    with open(path[:-len('.bin')] + '.fixes.csv', 'w') as out:
        out.write('# GPS instance 0: %d fixes (expected_fixes.py)\n' % len(fixes))
        out.write('utc_us,lat,lon,alt_m,byte\n')
        for f in fixes:
            out.write('%d,%s,%s,%s,%d\n' % f)
