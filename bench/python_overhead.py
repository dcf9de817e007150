#!/usr/bin/env python3
"""The Python module's overhead per call, side by side with the same calls
in C++ (asmplan_bench_search): the simple product's best plan on a built
graph (AO*), and the whole question from the product folder (load, blocking
relation, graph, best plan).

Both run on one core (this process pinned to it, the timings its
children): the two cores of a shared machine can differ in speed (on this
project's, one ran the C++ benchmark in 1.75 us, the other in 3.1 us). They
are timed in turns, fifteen rounds of a C++ process and a Python process
each, as the speed of a core drifts and a process's memory layout alone
moves a microsecond call by a few percent. A Python figure is the median of
5 timings of a loop of calls, a C++ one Google Benchmark's mean over at
least 0.3 s; the overhead printed is the median of the rounds' ratios.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [build]
"""

import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

import asmplan

ROOT = pathlib.Path(__file__).resolve().parents[1]
SIMPLE = str(ROOT / "assets" / "products" / "simple")
ROUNDS = 15


def per_call(fn, calls):
    timings = []
    for _ in range(5):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        timings.append((time.perf_counter() - start) / calls)
    return statistics.median(timings)


def cpp(build, name):
    out = subprocess.run(
        [str(build / "bin" / "asmplan_bench_search"), f"--benchmark_filter=^{name}$", "--benchmark_format=json",
         "--benchmark_min_time=0.3"],
        capture_output=True, text=True, check=True).stdout
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1}
    (bench,) = json.loads(out)["benchmarks"]
    return bench["real_time"] * unit[bench["time_unit"]]


def python_call(name):
    """The call of the row `name` and how many times to loop it."""
    if name == "best":
        return asmplan.load(SIMPLE).graph().best_plan, 20000
    return (lambda: asmplan.load(SIMPLE).graph().best_plan()), 50


def python(name):
    out = subprocess.run([sys.executable, __file__, "--time", name], capture_output=True, text=True, check=True).stdout
    return float(out)


def main(argv):
    if len(argv) == 3 and argv[1] == "--time":
        print(repr(per_call(*python_call(argv[2]))))
        return 0
    build = pathlib.Path(argv[1]) if len(argv) > 1 else ROOT / "build"
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    rows = [
        ("best plan on the built graph", "BM_SimpleProduct/aostar", "best"),
        ("load, graph and best plan", "BM_SimpleProductFromFolder", "whole"),
    ]
    print(f"{'call':32} {'C++':>12} {'Python':>12} {'overhead':>10}")
    for title, bench, name in rows:
        rounds = [(cpp(build, bench), python(name)) for _ in range(ROUNDS)]
        native = statistics.median(c for c, _ in rounds)
        py = statistics.median(p for _, p in rounds)
        overhead = statistics.median(p / c - 1 for c, p in rounds)
        spread = sorted(p / c - 1 for c, p in rounds)
        print(f"{title:32} {native * 1e6:10.2f}us {py * 1e6:10.2f}us {100 * overhead:9.1f}%"
              f"   (rounds: {100 * spread[0]:.1f}% to {100 * spread[-1]:.1f}%)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
