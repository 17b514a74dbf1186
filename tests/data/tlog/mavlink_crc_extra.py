#!/usr/bin/env python3
"""Prints the MAVLink message table of core/io/tlogmessages.cpp (id, CRC_EXTRA, base and full payload
length) from the XML message definitions of a dialect and the files it includes, e.g.

    python3 mavlink_crc_extra.py mavlink/message_definitions/v1.0/ardupilotmega.xml

CRC_EXTRA, as the MAVLink serialisation spec defines it: the X.25 (MCRF4XX) CRC of the message name and
a space, then per base field (not extensions) in wire order its type (without the array size), a space,
its name, a space, and for an array one byte holding its length; the extra byte is the CRC's low byte
XOR its high byte. Wire order: base fields sorted by the size of their element type, largest first
(stable); extensions after them in their declared order.
"""
import os
import sys
import xml.etree.ElementTree as ET

SIZES = {"char": 1, "int8_t": 1, "uint8_t": 1, "int16_t": 2, "uint16_t": 2, "int32_t": 4,
         "uint32_t": 4, "float": 4, "int64_t": 8, "uint64_t": 8, "double": 8}


def x25(data, crc=0xFFFF):
    for b in data:
        t = b ^ (crc & 0xFF)
        t = (t ^ (t << 4)) & 0xFF
        crc = ((crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4)) & 0xFFFF
    return crc


def split_type(t):
    if t == "uint8_t_mavlink_version":
        t = "uint8_t"
    if "[" in t:
        base, n = t.split("[")
        return base, int(n.rstrip("]"))
    return t, 0


def messages(path, seen):
    path = os.path.abspath(path)
    if path in seen:
        return
    seen.add(path)
    root = ET.parse(path).getroot()
    for inc in root.iter("include"):
        yield from messages(os.path.join(os.path.dirname(path), inc.text.strip()), seen)
    for m in root.iter("message"):
        base, ext, in_ext = [], [], False
        for child in m:
            if child.tag == "extensions":
                in_ext = True
            elif child.tag == "field":
                t, n = split_type(child.get("type"))
                (ext if in_ext else base).append((t, child.get("name"), n))
        wire = sorted(base, key=lambda f: -SIZES[f[0]])
        data = (m.get("name") + " ").encode()
        for t, name, n in wire:
            data += (t + " " + name + " ").encode()
            if n:
                data += bytes([n])
        crc = x25(data)
        size = lambda fs: sum(SIZES[t] * max(n, 1) for t, _, n in fs)
        yield int(m.get("id")), m.get("name"), (crc & 0xFF) ^ (crc >> 8), size(base), size(base) + size(ext)


def main():
    table = {}
    for path in sys.argv[1:]:
        for mid, name, extra, lo, hi in messages(path, set()):
            table.setdefault(mid, (name, extra, lo, hi))
    for mid in sorted(table):
        name, extra, lo, hi = table[mid]
        print("    { %d, %d, %d, %d }, // %s" % (mid, extra, lo, hi, name))


if __name__ == "__main__":
    main()
