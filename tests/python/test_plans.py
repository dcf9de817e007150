"""The searches from Python: the paper's figures for the simple product
(best cost 11, releasing the stick costs 7), and to_json() byte for byte the
command line's plan --json."""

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
