"""The searches from Python: the paper's figures for the simple product
(best cost 11, releasing the stick costs 7), and to_json() byte for byte the
command line's plan --json."""

import gc
import inspect
import json

import pytest

import asmplan
from conftest import SIMPLE, run_cli


def test_the_best_plan_costs_eleven_and_has_two_ties(simple_graph):
    best = simple_graph.best_plan(all=True)
    assert best and best.solved and best.direction == "assembly"
    assert best.cost == 11
    assert best.optimal_plans == 2 == len(best.plans)
    plan = best.plans[0]
    assert plan.cost == 11 and sum(s.weight for s in plan.steps) == 11
    assert sorted(s.hyperarc for s in plan.steps) == plan.hyperarcs
    last = plan.steps[-1]
    assert last.parent == 0 and str(last).endswith("-> cap+stick+receptacle+handle")
    assert all(type(s.operation) is str for s in plan.steps)
    assert plan.sequences() and all(sorted(seq) == plan.hyperarcs for seq in plan.sequences())


def test_releasing_the_stick_costs_seven(simple_graph):
    r = simple_graph.release("stick")
    assert r.cost == 7 and r.direction == "disassembly"
    assert str(r.plans[0].steps[0]).startswith("split cap+stick+receptacle+handle -> ")


def test_recovery_finishes_from_a_configuration(simple_graph):
    r = simple_graph.recover("cap+receptacle,stick,handle")
    assert r.solved and r.direction == "assembly"
    assert all(s.parent != simple_graph.find_node("cap+receptacle") for s in r.plans[0].steps)


def test_k_best_are_in_cost_order(simple_graph):
    costs = [p.cost for p in simple_graph.best_plan(k=5).plans]
    assert costs == sorted(costs) and costs[0] == 11 and len(costs) == 5


@pytest.mark.parametrize(
    "search, cli",
    [
        (lambda g: g.best_plan(), []),
        (lambda g: g.best_plan(all=True), ["--all"]),
        (lambda g: g.best_plan(k=3), ["--k", "3"]),
        (lambda g: g.release("stick+cap"), ["--release", "stick+cap"]),
        (lambda g: g.recover("cap+receptacle,stick,handle"), ["--from", "cap+receptacle,stick,handle"]),
    ],
)
def test_to_json_is_the_command_lines(simple_graph, search, cli):
    assert search(simple_graph).to_json() == run_cli("plan", SIMPLE, "--json", *cli)[1]
    with_orders = search(simple_graph).to_json(sequences=True, max_sequences=2)
    assert with_orders == run_cli("plan", SIMPLE, "--json", "--sequences", "--max-sequences", "2", *cli)[1]


def test_best_plan_takes_its_arguments_as_a_python_function_does(simple_graph):
    assert simple_graph.best_plan(True).to_json() == simple_graph.best_plan(all=True).to_json()
    assert [p.cost for p in simple_graph.best_plan(False, 3).plans] == [p.cost for p in simple_graph.best_plan(k=3).plans]
    assert len(simple_graph.best_plan(all=True, max_listed=1).plans) == 1
    assert str(inspect.signature(simple_graph.best_plan)) == "(all=False, k=0, max_listed=1000)"
    with pytest.raises(TypeError, match=r"at most 3 arguments \(4 given\)"):
        simple_graph.best_plan(True, 0, 10, 4)
    with pytest.raises(TypeError, match="unexpected keyword argument 'kk'"):
        simple_graph.best_plan(kk=3)
    with pytest.raises(TypeError, match="multiple values for argument 'all'"):
        simple_graph.best_plan(True, all=False)
    with pytest.raises(ValueError, match="k must be 0 or more, not -1"):
        simple_graph.best_plan(k=-1)
    with pytest.raises(TypeError):
        simple_graph.best_plan(k=1.5)
    with pytest.raises(TypeError):
        asmplan.Graph.best_plan("not a graph")


def test_a_list_cut_by_max_listed_says_so(simple_graph):
    cut = simple_graph.best_plan(all=True, max_listed=1)
    assert not cut.listed_all and cut.optimal_plans == 2
    assert cut.plans[0].hyperarcs == simple_graph.best_plan(all=True).plans[0].hyperarcs
    assert simple_graph.best_plan(all=True).listed_all


def test_a_result_is_a_plan_result_that_keeps_its_graph():
    result = asmplan.load(SIMPLE).graph().best_plan()  # the graph's only reference is the result's
    gc.collect()
    assert isinstance(result, asmplan.PlanResult)
    assert repr(result) == "<asmplan.PlanResult cost 11, 1 plan>"
    assert result.plans[0].graph.node_count == 12 and json.loads(result.to_json())["cost"] == 11
    assert result.optimal_plans is None and result.method == "ao*" and result.expanded > 0
    with pytest.raises(TypeError):
        asmplan.PlanResult()
    with pytest.raises(ValueError, match="max_sequences must be 0 or more"):
        result.to_json(sequences=True, max_sequences=-2)
