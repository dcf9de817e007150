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


def test_the_sessions_of_docs_python_md_run(monkeypatch, capsys, tmp_path):
    text = (SOURCE / "docs" / "python.md").read_text()
    blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
    assert len(blocks) >= 2
    (tmp_path / "assets").symlink_to(SOURCE / "assets")  # the paths of the text, whatever it writes kept here
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), namespace)
    out = capsys.readouterr().out.splitlines()
    # the steps the first session shows as comments are what it prints
    shown = [line[2:] for line in blocks[0].splitlines() if line.startswith("# ")]
    assert shown and out[: len(shown)] == shown
