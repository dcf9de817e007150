"""Fixtures of the Python module's tests (ctest runs them with pytest, the
module from the build tree on PYTHONPATH): the repository, the asmplan
binary to compare with, and the example product."""

import json
import os
import pathlib
import subprocess
import threading
import time

import pytest

SOURCE = pathlib.Path(os.environ.get("ASMPLAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("ASMPLAN_BINARY", str(SOURCE / "build" / "bin" / "asmplan"))
SIMPLE = str(SOURCE / "assets" / "products" / "simple")


def run_cli(*args, check=True):
    """The asmplan command's (exit code, standard output, standard error)."""
    r = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"asmplan {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r.returncode, r.stdout, r.stderr


def ticks_while(work):
    """How many times this thread woke (every millisecond) while work() ran
    in another: only a few when work holds the GIL all along."""
    done = threading.Event()
    ticks = 0

    def run():
        work()
        done.set()

    worker = threading.Thread(target=run)
    worker.start()
    while not done.is_set():
        ticks += 1  # pure Python: runs only while work has let go of the GIL
        time.sleep(0.001)
    worker.join()
    return ticks


def cli_json(*args):
    return json.loads(run_cli(*args)[1])


@pytest.fixture(scope="session")
def simple():
    import asmplan

    return asmplan.load(SIMPLE)


@pytest.fixture(scope="session")
def simple_graph(simple):
    return simple.graph()
