#!/usr/bin/env python3
"""The Python module's overhead per call, side by side with the same calls
in C++ (asmplan_bench_search): the simple product's best plan on a built
graph (AO*), and the whole question from the product folder (load, blocking
relation, graph, best plan). Each Python figure is the median of 15 timings
of a loop of calls; the C++ ones are Google Benchmark's.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [build]
"""

import json
import pathlib
import statistics
import subprocess
import sys
import time

import asmplan

ROOT = pathlib.Path(__file__).resolve().parents[1]
SIMPLE = str(ROOT / "assets" / "products" / "simple")


def per_call(fn, calls):
    timings = []
    for _ in range(15):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        timings.append((time.perf_counter() - start) / calls)
    return statistics.median(timings)


def cpp(build):
    out = subprocess.run(
        [str(build / "bin" / "asmplan_bench_search"), "--benchmark_filter=BM_SimpleProduct(/aostar|FromFolder)",
         "--benchmark_format=json", "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
        capture_output=True, text=True, check=True).stdout
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1}
    return {b["run_name"]: b["real_time"] * unit[b["time_unit"]]
            for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"}


def main(argv):
    build = pathlib.Path(argv[1]) if len(argv) > 1 else ROOT / "build"
    c = cpp(build)
    graph = asmplan.load(SIMPLE).graph()
    rows = [
        ("best plan on the built graph", c["BM_SimpleProduct/aostar"], per_call(graph.best_plan, 20000)),
        ("load, graph and best plan", c["BM_SimpleProductFromFolder"],
         per_call(lambda: asmplan.load(SIMPLE).graph().best_plan(), 50)),
    ]
    print(f"{'call':32} {'C++':>12} {'Python':>12} {'overhead':>10}")
    for name, native, python in rows:
        print(f"{name:32} {native * 1e6:10.2f}us {python * 1e6:10.2f}us {100 * (python / native - 1):9.1f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
