"""Fixtures of the Python module's tests (ctest runs them with pytest, the
module from the build tree on PYTHONPATH): the repository, the asmplan
binary to compare with, and the example product."""

import json
import os
import pathlib
import subprocess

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


def cli_json(*args):
    return json.loads(run_cli(*args)[1])


@pytest.fixture(scope="session")
def simple():
    import asmplan

    return asmplan.load(SIMPLE)


@pytest.fixture(scope="session")
def simple_graph(simple):
    return simple.graph()
