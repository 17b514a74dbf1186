#!/usr/bin/env python3
"""Issue #13's large-file check: a headless Skytrace run without figures on a 1 M-row truth file,
beside pandas reading the same file, in the same run on the same machine.

    tests/bench/compare_pandas.py [BUILD_DIR] [ROWS] [ROUNDS]

Writes the flight with make_big_flight.py (ROWS truth rows at 10 Hz, default 1,000,000; RF estimates
at 1 Hz) into a temporary folder, then alternates ROUNDS times (default 3):
  - `skytrace --headless --project F --out D --formats none --timings` in a child process: wall time
    and the child's peak RSS (getrusage, ru_maxrss);
  - pandas.read_csv of the truth file + pandas.to_datetime of its time column, in a child process
    (so that its RSS is its own): wall time and peak RSS.
Prints the medians and the ratio. pandas is not a dependency (Debian: python3-pandas); without it the
script says so and reports Skytrace alone; it uses this interpreter's pandas, else /usr/bin/python3's. Not a test: timings do not belong in ctest.
"""

import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))

PANDAS_CHILD = r"""
import sys, time
import pandas as pd
t0 = time.perf_counter()
frame = pd.read_csv(sys.argv[1])
frame["time"] = pd.to_datetime(frame["time"], utc=True)
elapsed = time.perf_counter() - t0
print(f"{elapsed:.6f} {len(frame)}")
"""


def run_with_rusage(args):
    """fork/exec with os.wait4: wall seconds, the child's own peak RSS (MiB), its stdout."""
    read_fd, write_fd = os.pipe()
    t0 = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        os.close(read_fd)
        os.dup2(write_fd, 1)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)
        try:
            os.execvp(args[0], args)
        finally:
            os._exit(127)
    os.close(write_fd)
    chunks = []
    while True:
        chunk = os.read(read_fd, 1 << 16)
        if not chunk:
            break
        chunks.append(chunk)
    os.close(read_fd)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t0
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.exit(f"{' '.join(args)} exited with {code}")
    return wall, usage.ru_maxrss / 1024.0, b"".join(chunks).decode()


def has_pandas(python):
    """Whether that interpreter imports pandas (Debian's lives in /usr/bin/python3, not in a venv)."""
    try:
        return subprocess.run([python, "-c", "import pandas"], capture_output=True).returncode == 0
    except OSError:
        return False


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    rows = int(sys.argv[2]) if len(sys.argv) > 2 else 1_000_000
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    skytrace = os.path.join(build, "app", "skytrace")
    if not os.access(skytrace, os.X_OK):
        sys.exit(f"{skytrace}: not built (make build first)")
    pandas_python = next((p for p in (sys.executable, "/usr/bin/python3") if has_pandas(p)), None)
    have_pandas = pandas_python is not None
    if not have_pandas:
        print("pandas is not installed (Debian: apt-get install python3-pandas): Skytrace alone")

    os.environ["QT_QPA_PLATFORM"] = "offscreen"
    with tempfile.TemporaryDirectory(prefix="skytrace-pandas-") as tmp:
        subprocess.run([sys.executable, os.path.join(HERE, "make_big_flight.py"), tmp, str(rows)],
                       check=True, stdout=subprocess.DEVNULL)
        project = os.path.join(tmp, "big.skytrace.json")
        truth = os.path.join(tmp, "truth.csv")
        size_mb = os.path.getsize(truth) / 1e6
        sky, pan = [], []
        for k in range(rounds):
            out = os.path.join(tmp, f"report{k}")
            sky.append(run_with_rusage([skytrace, "--headless", "--project", project, "--out", out,
                                        "--formats", "none"])[:2])
            if have_pandas:
                wall, rss, text = run_with_rusage([pandas_python, "-c", PANDAS_CHILD, truth])
                inner = float(text.split()[0])
                pan.append((wall, rss, inner))
        sky_wall = statistics.median(w for w, _ in sky)
        sky_rss = max(r for _, r in sky)
        print(f"truth file: {rows:,} rows, {size_mb:.1f} MB; {rounds} interleaved rounds, medians")
        print(f"skytrace --headless, no figures (read, prepare, analyze, tables, tracks): "
              f"{sky_wall:.3f} s wall, peak RSS {sky_rss:.0f} MiB")
        if have_pandas:
            pan_inner = statistics.median(i for _, _, i in pan)
            pan_wall = statistics.median(w for w, _, _ in pan)
            pan_rss = max(r for _, r, _ in pan)
            print(f"pandas read_csv + to_datetime of the truth alone: {pan_inner:.3f} s "
                  f"({pan_wall:.3f} s with interpreter start and import), peak RSS {pan_rss:.0f} MiB")
            print(f"ratio skytrace whole run / pandas read: {sky_wall / pan_inner:.2f} "
                  f"(/ pandas process: {sky_wall / pan_wall:.2f})")


if __name__ == "__main__":
    main()
