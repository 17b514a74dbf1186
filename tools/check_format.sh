#!/usr/bin/env bash
# Fails (exit 1) when a C++ file of the repository differs from what clang-format writes for it
# (.clang-format at the root), listing the files and the command that fixes them. Run by .ci/run
# before the build; run it yourself before a commit: `tools/check_format.sh` (or with file names).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
    echo "check_format: clang-format is not installed (apt-get install clang-format)" >&2
    exit 1
fi
if [ $# -gt 0 ]; then
    files=("$@")
elif git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files '*.cpp' '*.h')
else
    mapfile -t files < <(find app core document widgets tests tools -name '*.cpp' -o -name '*.h')
fi
bad=()
for f in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then
        bad+=("$f")
    fi
done
if [ ${#bad[@]} -gt 0 ]; then
    echo "check_format: ${#bad[@]} file(s) differ from clang-format's layout:" >&2
    printf '  %s\n' "${bad[@]}" >&2
    echo "fix with: clang-format -i ${bad[*]}" >&2
    exit 1
fi
echo "check_format: ${#files[@]} files formatted"
