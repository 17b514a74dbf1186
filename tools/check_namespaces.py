#!/usr/bin/env python3
"""Fails if a source file declares a namespace outside Skytrace's one scheme (docs/ARCHITECTURE.md,
"Names").

The scheme: everything is in `skytrace`; file-local helpers are in an anonymous namespace. A named
namespace inside `skytrace` is one of these, declared only where listed:
  - a folder whose short names would collide or mislead at the top level, named after the folder:
    tracking (core/tracking), sim (core/sim), rf (core/rf);
  - what it wraps: gdal (core/util/gdalhandles.h: GDAL's handles), projectfile (core/project: the
    project file's key tables and sections; not `project`, which the many variables of that name
    would hide);
  - the tests' shared helpers: test (tests/), bench (tests/bench), fuzz (tests/fuzz).
Usage: check_namespaces.py [REPO]   (exit 1 and one line per problem: file:line: what)
       check_namespaces.py --self-test   (checks that a stray namespace is caught)"""
import re
import sys
import tempfile
from pathlib import Path

SOURCE_DIRS = ['core', 'document', 'widgets', 'app', 'tools', 'tests']
# sub-namespace of skytrace -> the paths (prefixes, relative to the repo) that may declare it
ALLOWED = {
    'tracking': ['core/tracking/'],
    'sim': ['core/sim/'],
    'rf': ['core/rf/'],
    'gdal': ['core/util/gdalhandles.h'],
    'projectfile': ['core/project/'],
    'test': ['tests/'],
    'bench': ['tests/bench/'],
    'fuzz': ['tests/fuzz/'],
}
# `namespace a::b {` or `namespace a {` (not `namespace a = …;`, not `using namespace`)
DECLARATION = re.compile(r'^\s*(?:inline\s+)?namespace\s+([A-Za-z_][\w:]*)\s*\{')


def check(repo):
    repo = Path(repo)
    problems = []
    for d in SOURCE_DIRS:
        base = repo / d
        if not base.is_dir():
            continue
        for path in sorted(base.rglob('*')):
            if not path.is_file() or path.suffix not in {'.cpp', '.h'}:
                continue
            rel = path.relative_to(repo).as_posix()
            try:
                lines = path.read_text(encoding='utf-8').splitlines()
            except UnicodeDecodeError:
                continue
            # Nesting, so that `namespace skytrace { namespace sim {` counts as skytrace::sim.
            stack = []
            depth = 0
            for lineno, line in enumerate(lines, 1):
                m = DECLARATION.match(line)
                if m:
                    parts = [p for p in m.group(1).split('::') if p]
                    name = '::'.join([n for n, _ in stack] + parts)
                    problem = verdict(name, rel)
                    if problem:
                        problems.append(f'{rel}:{lineno}: namespace {name}: {problem}')
                    stack.append((m.group(1), depth))
                code = re.sub(r'//.*', '', line)
                code = re.sub(r'"(?:\\.|[^"\\])*"', '""', code)
                code = re.sub(r"'(?:\\.|[^'\\])*'", "''", code)
                depth += code.count('{') - code.count('}')
                while stack and depth <= stack[-1][1]:
                    stack.pop()
    return problems


def verdict(name, rel):
    parts = name.split('::')
    if parts[0] != 'skytrace':
        return 'not inside skytrace'
    if len(parts) == 1:
        return None
    sub = parts[1]
    if sub not in ALLOWED:
        return f'"{sub}" is not one of the scheme\'s ({", ".join(sorted(ALLOWED))})'
    if not any(rel.startswith(prefix) for prefix in ALLOWED[sub]):
        return f'"{sub}" belongs in {", ".join(ALLOWED[sub])}'
    if len(parts) > 2 and not (sub == 'test' and rel.startswith('tests/')):
        return 'nested more than one level'
    return None


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        repo = Path(tmp)
        (repo / 'core' / 'sim').mkdir(parents=True)
        (repo / 'core' / 'analysis').mkdir(parents=True)
        (repo / 'core' / 'sim' / 'ok.h').write_text('namespace skytrace::sim {\n}\nnamespace {\n}\n')
        (repo / 'core' / 'analysis' / 'ok.cpp').write_text(
            'namespace skytrace {\nnamespace {\nint f() { return 1; }\n}\n} // namespace skytrace\n')
        if check(repo):
            print('self-test: a file that follows the scheme was reported:', check(repo))
            return 1
        (repo / 'core' / 'analysis' / 'stray.h').write_text('namespace skytrace {\nnamespace analysis {\n}\n}\n')
        (repo / 'core' / 'analysis' / 'moved.h').write_text('namespace skytrace::sim {\n}\n')
        (repo / 'core' / 'analysis' / 'global.h').write_text('namespace helpers {\n}\n')
        problems = check(repo)
        expected = ['stray.h:2', 'moved.h:1', 'global.h:1']
        missing = [e for e in expected if not any(e in p for p in problems)]
        if missing or len(problems) != len(expected):
            print('self-test: expected problems at', expected, 'got', problems)
            return 1
    print('self-test: stray, misplaced and global namespaces are caught')
    return 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == '--self-test':
        return self_test()
    repo = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    problems = check(repo)
    for p in problems:
        print(p)
    if not problems:
        print('namespaces: every declaration follows the scheme')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
