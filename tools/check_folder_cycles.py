#!/usr/bin/env python3
"""Fails if the folders of core/ include each other in a cycle (docs/ARCHITECTURE.md: the folders of
a library depend on each other in one direction, as the libraries do).

A folder A depends on B when a file in core/A includes "B/…" (B a folder of core/). Any cycle
(A → … → A) is reported with the includes that close it.
Usage: check_folder_cycles.py [REPO]   (exit 1 and one line per cycle)
       check_folder_cycles.py --self-test   (checks that a cycle is caught)"""
import re
import sys
import tempfile
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s+"(\w+)/')


def graph(core):
    folders = {p.name for p in core.iterdir() if p.is_dir()}
    edges = {}
    for folder in sorted(folders):
        for path in sorted((core / folder).rglob('*')):
            if path.suffix not in {'.h', '.cpp'}:
                continue
            for lineno, line in enumerate(path.read_text(encoding='utf-8').splitlines(), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) in folders and m.group(1) != folder:
                    edges.setdefault((folder, m.group(1)), f'{path.relative_to(core.parent)}:{lineno}')
    return folders, edges


def cycles(core):
    folders, edges = graph(core)
    after = {f: sorted(b for a, b in edges if a == f) for f in folders}
    found = []
    # A cycle through an edge a → b: b reaches a. Each cycle reported once, from its smallest folder.
    for (a, b), where in sorted(edges.items()):
        path = route(after, b, a)
        if path and a == min(path + [a]):
            chain = [a] + path
            found.append(' → '.join(chain) + f' (first: {where})')
    return found


def route(after, start, goal):
    stack = [(start, [start])]
    seen = {start}
    while stack:
        node, path = stack.pop()
        if node == goal:
            return path
        for nxt in after.get(node, []):
            if nxt not in seen:
                seen.add(nxt)
                stack.append((nxt, path + [nxt]))
    return None


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        core = Path(tmp) / 'core'
        for folder in ('util', 'project', 'export'):
            (core / folder).mkdir(parents=True)
        (core / 'util' / 'a.h').write_text('#pragma once\n')
        (core / 'project' / 'p.cpp').write_text('#include "util/a.h"\n')
        (core / 'export' / 'e.cpp').write_text('#include "project/p.h"\n#include "util/a.h"\n')
        if cycles(core):
            print('self-test: an acyclic tree was reported:', cycles(core))
            return 1
        (core / 'project' / 'q.cpp').write_text('#include "export/e.h"\n')
        found = cycles(core)
        if len(found) != 1 or 'export → project → export' not in found[0]:
            print('self-test: expected the export/project cycle, got', found)
            return 1
    print('self-test: a cycle between two folders is caught')
    return 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == '--self-test':
        return self_test()
    repo = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    found = cycles(repo / 'core')
    for c in found:
        print('folder cycle:', c)
    if not found:
        print('core folders: no include cycle')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
