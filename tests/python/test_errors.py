"""Bad input raises asmplan.InputError (a ValueError) with the command
line's message, without its "asmplan: " prefix."""

import pytest

import asmplan
from conftest import SIMPLE, run_cli


def cli_error(*args):
    code, _, err = run_cli(*args, check=False)
    assert code == 2, err
    assert err.startswith("asmplan: ")
    return err[len("asmplan: "):].rstrip("\n")


def test_a_missing_product_is_an_input_error(tmp_path):
    missing = str(tmp_path / "none")
    with pytest.raises(asmplan.InputError) as e:
        asmplan.load(missing)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_error("count", missing)
    assert e.value.file == missing and e.value.reason


def test_a_broken_product_json_names_the_file_and_field(tmp_path):
    (tmp_path / "product.json").write_text('{"format": "asmplan-product/1", "name": "x", "parts": 3}')
    with pytest.raises(asmplan.InputError) as e:
        asmplan.load(str(tmp_path))
    assert str(e.value) == cli_error("count", str(tmp_path))
    assert e.value.place == "parts"


def test_a_bad_synthetic_family_is_an_input_error():
    with pytest.raises(asmplan.InputError, match="chain"):
        asmplan.synthetic("chain:0")


def test_unknown_parts_and_configurations_are_input_errors(simple_graph):
    with pytest.raises(asmplan.InputError, match='unknown part "bogus"'):
        simple_graph.release("bogus")
    with pytest.raises(asmplan.InputError) as e:
        simple_graph.recover("cap+handle,stick,receptacle")
    assert e.value.reason == cli_error("plan", SIMPLE, "--from", "cap+handle,stick,receptacle").split(": ", 2)[2]


def test_an_index_out_of_range_is_an_index_error(simple_graph):
    with pytest.raises(IndexError):
        simple_graph.node_name(12)
    with pytest.raises(IndexError):
        simple_graph.arc_children(15)
