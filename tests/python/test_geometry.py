"""The geometry from Python: the blocking relation and a split's
explanation as the command line's JSON gives them, and the import of a
folder of meshes into a product folder, as `asmplan import` writes it."""

import json
import pathlib

import pytest

import asmplan
from conftest import SIMPLE, SOURCE, cli_json, run_cli


def test_the_blocking_relation_is_the_command_lines(simple):
    assert simple.blocking() == cli_json("blocking", SIMPLE, "--json")
    along_z = next(d for d in simple.blocking()["directions"] if d["name"] == "+z")
    assert along_z["blocked_by"]["cap"] == []  # the cap comes off upwards


def test_a_synthetic_family_has_no_blocking_relation():
    with pytest.raises(asmplan.InputError, match="no geometry"):
        asmplan.synthetic("chain:3").blocking()


@pytest.mark.parametrize("split", ["cap|stick+receptacle+handle", "stick|cap+receptacle+handle"])
def test_explain_is_the_command_lines(simple, split):
    e = simple.explain(split)
    assert e == cli_json("explain", SIMPLE, "--split", split, "--json")
    assert e["feasible"] == (split.startswith("cap"))


def test_a_bad_split_is_an_input_error(simple):
    with pytest.raises(asmplan.InputError) as e:
        simple.explain("cap|cap+stick+receptacle+handle")
    code, _, err = run_cli("explain", SIMPLE, "--split", "cap|cap+stick+receptacle+handle", check=False)
    assert code == 2 and e.value.reason in err


BOLTED = str(SOURCE / "assets" / "products" / "bolted")  # a manifest and its meshes, in the assembled pose


def test_an_import_writes_the_folder_the_command_line_writes(tmp_path):
    product = asmplan.import_meshes(BOLTED, str(tmp_path / "py"), name="imported")
    run_cli("import", BOLTED, "--out", str(tmp_path / "cli"), "--name", "imported", "--no-check")
    assert (tmp_path / "py" / "product.json").read_text() == (tmp_path / "cli" / "product.json").read_text()
    assert sorted(p.name for p in (tmp_path / "py" / "meshes").iterdir()) == sorted(
        p.name for p in (tmp_path / "cli" / "meshes").iterdir()
    )
    assert product.name == "imported" and len(product) == len(asmplan.load(str(tmp_path / "cli")))
    assert product.graph().best_plan().cost == 20  # as the import's own check says
    assert not any(p.name.startswith("py.") for p in tmp_path.iterdir())  # no staging folder left


def test_an_import_does_not_replace_a_folder_unless_asked(tmp_path):
    meshes = str(pathlib.Path(SIMPLE) / "meshes")
    out = tmp_path / "p"
    asmplan.import_meshes(meshes, str(out))
    before = (out / "product.json").read_text()
    with pytest.raises(asmplan.InputError, match="already exists"):
        asmplan.import_meshes(meshes, str(out), name="other")
    assert (out / "product.json").read_text() == before
    asmplan.import_meshes(meshes, str(out), name="other", replace=True)
    assert json.loads((out / "product.json").read_text())["name"] == "other"


def test_an_import_of_nothing_is_an_input_error(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(asmplan.InputError):
        asmplan.import_meshes(str(tmp_path / "empty"), str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("file, flatten", [("bracket.step", False), ("nested.step", False), ("nested.step", True), ("simple.igs", False)])
def test_a_cad_file_imports_as_the_command_line_imports_it(tmp_path, file, flatten):
    source = str(SOURCE / "assets" / "products" / "step" / file)
    product = asmplan.import_meshes(source, str(tmp_path / "py"), name="cad", flatten=flatten)
    run_cli("import", source, "--out", str(tmp_path / "cli"), "--name", "cad", "--no-check", *(["--flatten"] if flatten else []))
    assert (tmp_path / "py" / "product.json").read_text() == (tmp_path / "cli" / "product.json").read_text()
    assert len(product) == len(asmplan.load(str(tmp_path / "cli")))


def test_the_cad_reader_is_loaded_only_for_a_cad_file():
    import subprocess
    import sys

    code = (
        "import sys, tempfile, asmplan; asmplan.import_meshes(%r, tempfile.mkdtemp() + '/p');"
        "print('asmplan._cad' in sys.modules)"
    )
    for source, loaded in [(BOLTED, "False"), (str(SOURCE / "assets/products/step/bracket.step"), "True")]:
        out = subprocess.run([sys.executable, "-c", code % source], capture_output=True, text=True, check=True).stdout
        assert out.strip() == loaded, source
