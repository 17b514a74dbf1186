#!/usr/bin/env bash
# Runs every libFuzzer harness for SECONDS seconds (default 600) over a scratch copy of its seed
# corpus (the committed tests/fuzz/corpus/<name> is never written). Configures and builds the fuzz
# tree first (BUILD_FUZZ, default build-fuzz, with clang-14 or clang). Prints, per harness, the
# executions, execs/s and the final coverage (libFuzzer's cov: / ft:); exits 1 on any finding, whose
# input is kept in $FUZZ_ARTIFACTS (default build-fuzz/artifacts). Skipped with a message (exit 0)
# when no clang with libFuzzer is installed.
#   tests/fuzz/run.sh [SECONDS] [harness...]
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_EACH=${1:-${FUZZ_SECONDS:-600}}
shift || true
BUILD_FUZZ=${BUILD_FUZZ:-build-fuzz}
JOBS=${JOBS:-2}
ALL=(csv_tokenizer track_reader sensor_reader time_parser project_roundtrip kml_reader ulog_parser dataflash_parser tlog_parser)
HARNESSES=("$@")
[ $# -gt 0 ] || HARNESSES=("${ALL[@]}")

CLANGXX=$(command -v clang++-14 || command -v clang++ || true)
CLANG=$(command -v clang-14 || command -v clang || true)
if [ -z "$CLANGXX" ] || ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char *, unsigned long) { return 0; }' \
        | "$CLANGXX" -x c++ -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
    echo "fuzz: no clang with libFuzzer found: the fuzz harnesses are skipped"
    exit 0
fi

if [ ! -f "$BUILD_FUZZ/build.ninja" ]; then
    CC=$CLANG CXX=$CLANGXX cmake -S . -B "$BUILD_FUZZ" -G Ninja -DSKYTRACE_FUZZ=ON \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYTRACE_BUILD_GUI=OFF -DSKYTRACE_BUILD_TESTS=OFF \
        -DSKYTRACE_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$BUILD_FUZZ" --target fuzzers --parallel "$JOBS"

ARTIFACTS=${FUZZ_ARTIFACTS:-$BUILD_FUZZ/artifacts}
mkdir -p "$ARTIFACTS"
# malloc_context_size=0: ASan records no allocation stacks (they were a quarter of the CSV
# harness's time); a finding's input replays with full stacks when run without it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=1:malloc_context_size=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export QT_QPA_PLATFORM=offscreen LC_ALL=C.UTF-8
failed=0
for name in "${HARNESSES[@]}"; do
    work=$(mktemp -d "${TMPDIR:-/tmp}/skytrace-fuzz-$name.XXXXXX")
    cp tests/fuzz/corpus/"$name"/* "$work"/
    log="$ARTIFACTS/$name.log"
    set +e
    "$BUILD_FUZZ/tests/fuzz/fuzz_$name" -max_total_time="$SECONDS_EACH" -max_len=4096 -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$ARTIFACTS/$name-" \
        "$work" >"$log" 2>&1
    rc=$?
    set -e
    rm -rf "$work"
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1)
    if [ $rc -ne 0 ]; then
        failed=1
        echo "fuzz $name: FINDING (exit $rc), input and log in $ARTIFACTS/:"
        grep -E 'ERROR|runtime error|fuzz check failed|SUMMARY' "$log" | head -5
    else
        echo "fuzz $name: ${execs:-?} executions, ${rate:-?} execs/s, ${cov:-cov ?} in ${SECONDS_EACH} s"
    fi
done
exit $failed
