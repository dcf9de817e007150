"""The example script of examples/python, as docs/python.md and the README
run it."""

import os
import subprocess
import sys

from conftest import SIMPLE, SOURCE


def test_the_example_prints_the_best_plans_and_the_repair():
    r = subprocess.run(
        [sys.executable, str(SOURCE / "examples" / "python" / "best_plan.py"), SIMPLE],
        capture_output=True, text=True, env=os.environ,
    )
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0] == "simple: 4 parts, 12 subassemblies, 15 hyperarcs, 8 plans"
    assert lines[1] == "best cost 11, 2 optimal plans"
    assert "releasing stick costs 7:" in lines


def test_the_example_refuses_a_missing_product(tmp_path):
    r = subprocess.run(
        [sys.executable, str(SOURCE / "examples" / "python" / "best_plan.py"), str(tmp_path / "none")],
        capture_output=True, text=True, env=os.environ,
    )
    assert r.returncode == 2 and r.stderr.startswith("asmplan: ") and "none" in r.stderr


def test_the_first_session_of_docs_python_md_runs(monkeypatch, capsys):
    text = (SOURCE / "docs" / "python.md").read_text()
    block = text.split("## A first session", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(SOURCE)
    exec(compile(block, "docs/python.md", "exec"), {})
    out = capsys.readouterr().out.splitlines()
    # the steps the text shows as comments are what it prints
    shown = [line[2:] for line in block.splitlines() if line.startswith("# ")]
    assert out[: len(shown)] == shown
