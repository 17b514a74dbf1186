#!/usr/bin/env python3
"""Fails if a source file cites a document, or a section of the design, that the repository lacks.

Checked citations, in the code (core, document, widgets, app, tools, tests, packaging, the build files, .ci)
and in README.md, CHANGELOG.md and docs/*.md:
  - "DESIGN §n", "DESIGN.md §n", "DESIGN §n–m": docs/DESIGN.md has a heading "## n." for each n;
  - a path such as docs/imm.md or resources/demo/README.md: the file exists (relative to the repo);
  - a bare document name (README.md, CHANGELOG.md, CONVENTIONS.md, …): it exists at the top level or
    in docs/;
  - every file or folder the "Where to add…" table of docs/ARCHITECTURE.md names in `code` (a
    `dir/name.*` glob matches a file, a `file.cpp::function` names its file; `<name>` placeholders
    and paths outside the repository are skipped): a newcomer following a row finds every file.
Usage: check_doc_references.py [REPO]   (exit 1 and one line per problem: file:line: what)
       check_doc_references.py --self-test   (checks that a missing citation is caught)"""
import re
import sys
import tempfile
from pathlib import Path

SOURCE_DIRS = ['core', 'document', 'widgets', 'app', 'tools', 'tests', 'packaging', '.ci']
TOP_FILES = ['CMakeLists.txt', 'Makefile', 'README.md', 'CHANGELOG.md']
SUFFIXES = {'.cpp', '.h', '.txt', '.py', '.sh', '.cmake', '.md', ''}
SECTION = re.compile(r'DESIGN(?:\.md)?\s?§\s?(\d+)(?:\s?[–-]\s?(\d+))?')
PATH = re.compile(r'(?<![\w/.])((?:[\w.-]+/)+[\w.-]+\.(?:md|png|svg|tex))\b')
BARE = re.compile(r'(?<![\w/.])([A-Z][A-Z_]+\.md)\b')


def files(repo):
    for name in TOP_FILES:
        if (repo / name).is_file():
            yield repo / name
    for d in SOURCE_DIRS + ['docs']:
        base = repo / d
        if not base.is_dir():
            continue
        for p in sorted(base.rglob('*')):
            if p.is_file() and p.suffix in SUFFIXES and 'data' not in p.relative_to(repo).parts[:2]:
                yield p


def check(repo):
    repo = Path(repo)
    design = repo / 'docs' / 'DESIGN.md'
    sections = set()
    if design.is_file():
        sections = {int(m.group(1)) for m in re.finditer(r'^## (\d+)\.', design.read_text(), re.M)}
    problems = []
    for path in files(repo):
        try:
            text = path.read_text(encoding='utf-8')
        except UnicodeDecodeError:
            continue
        rel = path.relative_to(repo)
        if rel == Path('tools/check_doc_references.py'):
            continue  # its own examples
        lines = text.splitlines()
        for lineno, line in enumerate(lines, 1):
            previous = lines[lineno - 2] if lineno > 1 else ''  # a URL continued in a string literal
            for m in SECTION.finditer(line):
                first = int(m.group(1))
                last = int(m.group(2)) if m.group(2) else first
                for n in range(first, last + 1):
                    if n not in sections:
                        problems.append(f'{rel}:{lineno}: cites DESIGN §{n}, which docs/DESIGN.md lacks')
            for m in PATH.finditer(line):
                if 'http' in line or 'http' in previous:
                    continue  # URLs, not repository files
                target = m.group(1)
                if target.startswith(('build', 'http', '../', 'reference/', 'data/')) or '*' in target:
                    continue
                if not (repo / target).exists() and not (path.parent / target).exists():
                    problems.append(f'{rel}:{lineno}: cites {target}, which the repository lacks')
            for m in BARE.finditer(line):
                name = m.group(1)
                if not ((repo / name).exists() or (repo / 'docs' / name).exists()):
                    problems.append(f'{rel}:{lineno}: cites {name}, which the repository lacks')
    problems += where_to_add(repo)
    return problems


WHERE_TO_ADD = re.compile(r'^## Where to add', re.M)
CODE = re.compile(r'`([^`\s]+)`')
REPO_ROOTS = ('core/', 'document/', 'widgets/', 'app/', 'tools/', 'tests/', 'docs/', 'translations/',
              'packaging/', 'resources/', '.ci/')


def where_to_add(repo):
    """The files the "Where to add…" table of docs/ARCHITECTURE.md names must exist."""
    architecture = repo / 'docs' / 'ARCHITECTURE.md'
    if not architecture.is_file():
        return []
    text = architecture.read_text(encoding='utf-8')
    start = WHERE_TO_ADD.search(text)
    if not start:
        return ['docs/ARCHITECTURE.md: no "Where to add…" section']
    problems = []
    first_line = text.count('\n', 0, start.start()) + 1
    lines = text[start.start():].splitlines()
    for offset, line in enumerate(lines[1:], 1):
        if line.startswith('## '):
            break
        if not line.startswith('|'):
            continue
        for m in CODE.finditer(line):
            target = m.group(1).split('::')[0].rstrip('.,;:)')
            if not target.startswith(REPO_ROOTS) or '<' in target or '{' in target:
                continue
            found = list(repo.glob(target)) if '*' in target else ([repo / target] if (repo / target).exists() else [])
            if not found:
                problems.append(f'docs/ARCHITECTURE.md:{first_line + offset}: the "Where to add…" table names '
                                f'{target}, which the repository lacks')
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        repo = Path(tmp)
        (repo / 'docs').mkdir()
        (repo / 'core').mkdir()
        (repo / 'docs' / 'DESIGN.md').write_text('## 1. Layout\n## 2. Inputs\n')
        (repo / 'core' / 'a.cpp').write_text('// DESIGN §2, docs/DESIGN.md\n')
        assert check(repo) == [], check(repo)
        (repo / 'core' / 'b.h').write_text('// DESIGN §1–3 and docs/gone.md and NOTES.md\n')
        found = check(repo)
        assert len(found) == 3 and 'DESIGN §3' in found[0] and 'docs/gone.md' in found[1] \
            and 'NOTES.md' in found[2], found
        (repo / 'core' / 'b.h').unlink()
        (repo / 'core' / 'x.h').write_text('')
        (repo / 'docs' / 'ARCHITECTURE.md').write_text(
            '## Where to add…\n| a | `core/x.*`, `core/x.h::f`, `core/<name>.h` | `core/gone.cpp` |\n## Next\n`core/also.h`\n')
        found = check(repo)
        assert len(found) == 1 and 'core/gone.cpp' in found[0] and ':2:' in found[0], found
    print('self-test passed')
    return 0


def main():
    if sys.argv[1:] == ['--self-test']:
        return self_test()
    repo = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
    problems = check(repo)
    for p in problems:
        print(p)
    print(f'{len(problems)} missing citation(s)' if problems else 'every cited document and section exists')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
