#!/usr/bin/env python3
"""Issue #13's filter-step comparison: Skytrace's EKF step (bench_ekf, BM_EkfStep) beside FilterPy's
KalmanFilter doing the same constant-velocity step (predict + update with a 2-D position
measurement), measured in the same run on the same machine.

    tests/bench/compare_filterpy.py [BUILD_DIR]

FilterPy is not a dependency (nor a Debian package): without it the script says so, prints
Skytrace's figures alone and exits 0. The FilterPy filter gets the same model as Skytrace's CV
filter: F = [[I, T I], [0, I]] with T ≈ 1 s, the continuous white-noise Q of DESIGN §6 (q·[[T³/3,
T²/2], [T²/2, T]] per axis), R = diag(50, 50), the same 1,024-point flight repeated. Not a test:
timings do not belong in ctest.
"""

import json
import math
import os
import random
import subprocess
import sys
import time


def skytrace_steps(build):
    """CPU ns per step of BM_EkfStep<CV/CA/CT> (median of 5)."""
    exe = os.path.join(build, "tests", "bench", "bench_ekf")
    if not os.access(exe, os.X_OK):
        sys.exit(f"{exe}: not built (make build first)")
    out = subprocess.run([exe, "--benchmark_filter=BM_EkfStep<", "--benchmark_repetitions=5",
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    steps = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            model = b["run_name"].split("::")[-1].rstrip(">").replace("Model", "")
            steps[model] = b["cpu_time"]  # ns (bench_ekf's default unit)
    return steps


def flight(n):
    """The bench's flight: a gently turning 15 m/s track, ~1 Hz with jitter, 7 m noise."""
    rng = random.Random(1)
    t = x = y = heading = 0.0
    out = []
    for k in range(n):
        dt = rng.uniform(0.8, 1.2) if k else 0.0
        t += dt
        heading += 0.05 * dt * math.sin(0.01 * k)
        x += 15 * dt * math.cos(heading)
        y += 15 * dt * math.sin(heading)
        out.append((dt, x + rng.gauss(0, 7), y + rng.gauss(0, 7)))
    return out


def filterpy_step_ns(rounds=5, steps=20_000):
    import numpy as np
    from filterpy.kalman import KalmanFilter

    data = flight(1024)
    q = 0.5
    best = []
    for _ in range(rounds):
        kf = KalmanFilter(dim_x=4, dim_z=2)
        kf.H = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]])
        kf.R = np.diag([50.0, 50.0])
        kf.x = np.array([data[0][1], data[0][2], 0.0, 0.0])
        kf.P = np.diag([50.0, 50.0, 100.0, 100.0])
        k = 1
        t0 = time.process_time()
        for _ in range(steps):
            T, zx, zy = data[k]
            F = np.eye(4)
            F[0, 2] = F[1, 3] = T
            b = np.array([[T ** 3 / 3, T ** 2 / 2], [T ** 2 / 2, T]]) * q
            Q = np.zeros((4, 4))
            Q[np.ix_([0, 2], [0, 2])] = b
            Q[np.ix_([1, 3], [1, 3])] = b
            kf.predict(F=F, Q=Q)
            kf.update(np.array([zx, zy]))
            k = k + 1 if k + 1 < len(data) else 1
        best.append((time.process_time() - t0) / steps * 1e9)
    best.sort()
    return best[len(best) // 2]


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    steps = skytrace_steps(build)
    print("Skytrace EKF step (bench_ekf, CPU, median of 5): "
          + ", ".join(f"{m} {ns:.1f} ns" for m, ns in steps.items()))
    try:
        import filterpy  # noqa: F401
    except ImportError:
        print("FilterPy is not installed (it is not a Debian package; pip install filterpy where the "
              "network allows): no comparison")
        return
    ns = filterpy_step_ns()
    print(f"FilterPy KalmanFilter CV step (predict + update, CPU, median of 5 rounds): {ns:,.0f} ns")
    if "Cv" in steps:
        print(f"ratio FilterPy / Skytrace (CV): {ns / steps['Cv']:.0f}x")


if __name__ == "__main__":
    main()
