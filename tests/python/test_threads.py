"""Long calls release the GIL, Ctrl-C stops a long build, progress is
reported, and many calls do not leak."""

import os
import signal
import threading
import time

import pytest

import asmplan
from conftest import SIMPLE, ticks_while


def test_another_thread_runs_while_a_large_graph_builds():
    product = asmplan.synthetic("complete:15")
    assert ticks_while(lambda: product.graph().counts()) > 20


def test_progress_is_reported_during_a_long_build():
    seen = []
    asmplan.synthetic("complete:13").graph(progress=lambda expanded, found, arcs: seen.append((expanded, found, arcs)))
    assert seen and all(e <= f for e, f, _ in seen)
    assert [e for e, _, _ in seen] == sorted(e for e, _, _ in seen)


def test_an_exception_in_the_progress_callback_stops_the_build():
    def fail(*_):
        raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        asmplan.synthetic("complete:13").graph(progress=fail)


def test_ctrl_c_stops_a_long_build():
    product = asmplan.synthetic("complete:16")
    timer = threading.Timer(0.1, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        product.graph()
    timer.join()
    assert time.monotonic() - start < 5


def resident_kb():
    return int(open("/proc/self/statm").read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


@pytest.mark.skipif(os.environ.get("ASMPLAN_SANITIZED") == "1", reason="ASan's quarantine holds freed memory")
def test_many_calls_do_not_leak():
    """Leaking the product and its analysis once a call grows the resident
    memory by 9 MB over these hundred calls; without a leak it stays within
    a few hundred kB."""

    def once(k):
        g = asmplan.load(SIMPLE).graph()
        g.best_plan(all=True).plans[0].steps
        g.release("stick")
        if k % 20 == 0:
            g.best_plan().to_json()
        g.counts()
        g.arc_weights.sum()

    for k in range(20):
        once(k)
    before = resident_kb()
    for k in range(100):
        once(k)
    assert resident_kb() - before < 2_000


def test_another_thread_runs_during_a_long_search():
    graph = asmplan.synthetic("complete:13").graph()  # 788,970 hyperarcs; the 20,000 cheapest plans take 0.3 s
    assert ticks_while(lambda: graph.best_plan(k=20000)) > 20
