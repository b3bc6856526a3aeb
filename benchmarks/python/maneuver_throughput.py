#!/usr/bin/env python3
"""Throughput of the vectorised fourws.constrained_maneuver (issue 14's goals: >= 1e6 ICRs/s
and within 1.5x of the C++ per-ICR time), side by side with the C++ Google Benchmark
BM_ConstrainedManeuver (benchmarks/core/kinematics_bench.cpp) on the same distribution of
ICRs: R log-uniform over 1e-2 p .. 1e3 p, beta uniform, both directions, V 0.1 .. 3 m/s.

  PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/maneuver_throughput.py \
      --bench build/benchmarks/core/fourws-bench-kinematics

The Python figure includes what the C++ benchmark does not: validating every element
(Icr::polar, IcrMotion::withSpeed) and writing the (N, 4) output arrays. Timing goals live
here, never in the tests.
"""

import argparse
import json
import subprocess
import time

import numpy as np

import fourws


def icrs(n, seed=2026):
    rng = np.random.default_rng(seed)
    p = fourws.RobotGeometry.paper().p
    R = p * np.exp(rng.uniform(np.log(1e-2), np.log(1e3), n))
    beta = rng.uniform(-np.pi, np.pi, n)
    d = rng.integers(0, 2, n)
    V = rng.uniform(0.1, 3.0, n)
    return R, beta, d, V


def python_ns_per_icr(n, repeats):
    """(wall, CPU) ns per ICR of one call on n ICRs, the fastest of `repeats` calls each."""
    geom = fourws.RobotGeometry.paper()
    R, beta, d, V = icrs(n)
    fourws.constrained_maneuver(geom, R, beta, d, V)  # warm up
    wall = cpu = float("inf")
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        fourws.constrained_maneuver(geom, R, beta, d, V)
        wall = min(wall, time.perf_counter() - w0)
        cpu = min(cpu, time.process_time() - c0)
    return wall / n * 1e9, cpu / n * 1e9


def cpp_ns_per_icr(bench):
    out = subprocess.run(
        [bench, "--benchmark_filter=^BM_ConstrainedManeuver$", "--benchmark_repetitions=5",
         "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median" and b["time_unit"] == "ns":
            return b["real_time"], b["cpu_time"]
    raise RuntimeError("no median of BM_ConstrainedManeuver in the benchmark's output")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="ICRs per call")
    ap.add_argument("--repeats", type=int, default=5, help="calls; the fastest is reported")
    ap.add_argument("--bench", help="the fourws-bench-kinematics binary, for the C++ figure")
    a = ap.parse_args()
    # Wall and CPU time both: on a loaded machine the wall time includes the waits for a core.
    py_wall, py_cpu = python_ns_per_icr(a.n, a.repeats)
    print(f"python constrained_maneuver, {a.n} ICRs per call, best of {a.repeats}: "
          f"wall {py_wall:.1f} ns per ICR ({1e3 / py_wall:.2f} M ICRs/s), "
          f"CPU {py_cpu:.1f} ns per ICR ({1e3 / py_cpu:.2f} M ICRs/s)")
    if a.bench:
        cpp_wall, cpp_cpu = cpp_ns_per_icr(a.bench)
        print(f"C++ BM_ConstrainedManeuver, median of 5: wall {cpp_wall:.1f} ns, "
              f"CPU {cpp_cpu:.1f} ns per ICR")
        print(f"ratio python / C++: wall {py_wall / cpp_wall:.2f}, CPU {py_cpu / cpp_cpu:.2f}")


if __name__ == "__main__":
    main()
