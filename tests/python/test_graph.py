"""The AND/OR graph from Python: the paper's figures for the simple product,
the arrays as NumPy views of the graph's own memory, exact counts as Python
ints equal to the command line's."""

import gc
import math

import numpy as np
import pytest

import asmplan
from conftest import SIMPLE, cli_json, run_cli


def test_the_simple_product_has_twelve_nodes_and_fifteen_hyperarcs(simple_graph):
    g = simple_graph
    assert (g.node_count, g.hyperarc_count) == (12, 15)
    assert g.assemblable and g.reason == ""
    assert g.node_names[0] == "cap+stick+receptacle+handle"
    assert g.node_parts(3) == g.node_name(3).split("+")
    assert g.find_node("stick+cap") == g.node_names.index("cap+stick")
    assert g.find_node("cap+handle") is None  # not connected


def test_counts_are_the_command_lines(simple_graph):
    cli = cli_json("count", SIMPLE, "--json")
    counts = simple_graph.counts()
    assert counts == {k: int(v) for k, v in cli.items()}
    assert all(type(v) is int for v in counts.values())


def test_large_counts_are_exact_python_ints():
    g = asmplan.synthetic("chain:40").graph()
    cli = cli_json("count", "--synthetic", "chain:40", "--json")
    counts = g.counts()
    assert counts == {k: int(v) for k, v in cli.items()}
    # a chain's plans are its bracketings: the Catalan number C(N-1)
    assert counts["trees"] == math.comb(78, 39) // 40 > 2**64
    assert counts["nodes"] == 40 * 41 // 2


def test_arrays_are_read_only_views_of_the_graph(simple_graph):
    g = simple_graph
    begin, children, weights = g.arc_begin, g.children, g.arc_weights
    assert begin.dtype == np.uint32 and begin.shape == (g.node_count + 1,)
    assert children.shape == (g.hyperarc_count, 2) and g.child_begin.size == 0
    assert weights.dtype == np.int32 and weights.shape == (g.hyperarc_count,)
    for a in (begin, children, weights, g.node_masks, g.arc_directions, g.arc_operations):
        assert not a.flags.writeable and not a.flags.owndata
        with pytest.raises(ValueError):
            a[0] = 0
    # the same memory each time: nothing copied
    assert g.arc_begin.__array_interface__["data"][0] == begin.__array_interface__["data"][0]
    parents = g.arc_parents
    for h in range(g.hyperarc_count):
        assert parents[h] == g.arc_parent(h)
        assert list(children[h]) == g.arc_children(h)
        assert begin[parents[h]] <= h < begin[parents[h] + 1]
    for n in range(g.node_count):
        bits = int(g.node_masks[n, 0])
        assert [g.part_names[i] for i in range(len(g.part_names)) if bits >> i & 1] == g.node_parts(n)


def test_a_view_keeps_its_graph_alive():
    weights = asmplan.load(SIMPLE).graph().arc_weights
    gc.collect()
    assert weights.sum() == sum(int(w) for w in weights) > 0


def test_k_connectors_give_a_flat_child_array():
    g = asmplan.synthetic("complete:5").graph(max_arity=3)
    assert g.child_begin.shape == (g.hyperarc_count + 1,)
    assert g.children.shape == (int(g.child_begin[-1]),)
    arity = np.diff(g.child_begin)
    assert arity.min() == 2 and arity.max() == 3


def test_a_limit_raises_limit_error():
    with pytest.raises(asmplan.LimitError, match="nodes"):
        asmplan.synthetic("complete:12").graph(max_nodes=100)
    with pytest.raises(asmplan.LimitError):
        asmplan.synthetic("complete:12").graph(time_limit=1e-6)


def test_a_product_that_cannot_come_apart_has_its_one_node_and_says_why(tmp_path):
    # the simple product's meshes without their poses: the cap sits inside the stick
    product = asmplan.import_meshes(SIMPLE + "/meshes", str(tmp_path / "p"))
    g = product.graph()
    assert not g.assemblable and (g.node_count, g.hyperarc_count) == (1, 0)
    code, _, err = run_cli("plan", str(tmp_path / "p"), check=False)
    assert code == 3 and err.rstrip("\n").endswith(": " + g.reason)
    assert not g.best_plan()


def test_the_state_graph_has_the_counted_states_and_sequences(simple_graph):
    s = simple_graph.state_graph()
    counts = simple_graph.counts()
    assert len(s) == len(s.configurations) == counts["states"] == 11
    assert s.count_paths() == counts["sequences"] == 10
    assert s.initial == 0 and s.configurations[0] == list(range(8, 12))  # every part alone
    assert s.configurations[s.final] == [0]
    assert s.edges.shape[1] == 3 and all(simple_graph.arc_parent(int(h)) in s.configurations[int(t)] for _, t, h in s.edges)


def test_a_state_graph_beyond_its_limit_is_refused():
    with pytest.raises(asmplan.InputError, match="configurations, more than 1000"):
        asmplan.synthetic("complete:8").graph().state_graph(max_states=1000)


@pytest.mark.parametrize("states", [False, True])
def test_graph_to_json_is_the_command_lines(simple_graph, states):
    assert simple_graph.to_json(states=states) == run_cli("graph", SIMPLE, "--json", *(["--states"] if states else []))[1]
