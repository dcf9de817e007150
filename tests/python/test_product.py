"""Products from Python: loaded folders and synthetic families, their parts,
liaisons and declarations."""

import json
import pathlib

import numpy as np

import asmplan
from conftest import SIMPLE


def test_the_simple_product_has_its_four_parts_and_three_liaisons(simple):
    assert simple.name == "simple"
    assert len(simple) == 4
    assert simple.part_names == ["cap", "stick", "receptacle", "handle"]
    assert [p.index for p in simple.parts] == [0, 1, 2, 3]
    assert all(p.mesh_file for p in simple.parts)
    assert simple.has_geometry
    written = json.loads((pathlib.Path(SIMPLE) / "product.json").read_text())["liaisons"]
    assert [l.parts for l in simple.liaisons] == [tuple(l["parts"]) for l in written]
    assert [l.operation for l in simple.liaisons] == [l["operation"] for l in written]
    assert simple.liaisons[0].joint == "rigid"
    pose = simple.parts[0].pose
    assert pose.shape == (4, 4) and np.allclose(pose[3], [0, 0, 0, 1])


def test_a_product_json_loads_as_its_folder():
    assert asmplan.load(SIMPLE + "/product.json").part_names == asmplan.load(SIMPLE).part_names


def test_a_synthetic_family_has_no_geometry():
    chain = asmplan.synthetic("chain:5")
    assert len(chain) == 5 and not chain.has_geometry
    assert len(chain.liaisons) == 4


def test_declared_subassemblies_come_as_names(tmp_path):
    product = json.loads((pathlib.Path(SIMPLE) / "product.json").read_text())
    product["subassemblies"] = [{"name": "top", "parts": ["cap", "stick", "receptacle"]}]
    (tmp_path / "product.json").write_text(json.dumps(product))
    (tmp_path / "meshes").symlink_to(pathlib.Path(SIMPLE) / "meshes")
    p = asmplan.load(str(tmp_path))
    assert p.subassemblies == {"top": ["cap", "stick", "receptacle"]}
    assert p.interchangeable == {}
