"""Graph.schedule(): the workstation's least actions for each arrival
order, as `asmplan schedule` computes them."""

import os
import signal
import threading
import time

import pytest

import asmplan
from conftest import SIMPLE, run_cli, ticks_while


def test_the_simple_product_over_its_24_arrival_orders(simple_graph):
    s = simple_graph.schedule()
    assert s.solved and s.arms == 2 and s.orders_kind == "all"
    assert len(s.orders) == 24
    assert len({tuple(o) for o in s.orders}) == 24  # each order once
    assert all(sorted(o) == ["cap", "handle", "receptacle", "stick"] for o in s.orders)
    assert s.average == pytest.approx({"fixed": 59 / 6, "precedence": 59 / 6, "andor": 8.0})
    assert s.fixed_sequence == "receptacle|handle; receptacle+handle|stick; stick+receptacle+handle|cap"
    assert s.obstacles == {} and s.partial is None
    for f, p, a in zip(*(s.least_actions[k] for k in ("fixed", "precedence", "andor"))):
        # 4 acquisitions and 3 mates at least; the AND/OR graph allows every
        # order the precedence diagram allows, which allows the fixed one's.
        assert 7 <= a <= p <= f


def test_to_json_is_the_commands_json(simple_graph):
    cases = [
        ({}, []),
        ({"online": True, "actions": True}, ["--online", "--actions"]),
        ({"arms": 3, "orders": "sample:5:3"}, ["--arms", "3", "--orders", "sample:5:3"]),
        (
            {"fixed": "cap|stick; cap+stick|receptacle; cap+stick+receptacle|handle", "orders": "cap,stick,receptacle,handle; handle,receptacle,stick,cap"},
            ["--fixed", "cap|stick; cap+stick|receptacle; cap+stick+receptacle|handle", "--orders", "cap,stick,receptacle,handle; handle,receptacle,stick,cap"],
        ),
    ]
    for kwargs, args in cases:
        assert simple_graph.schedule(**kwargs).to_json() == run_cli("schedule", SIMPLE, "--json", *args)[1], kwargs


def test_actions_and_the_online_policy(simple_graph):
    s = simple_graph.schedule(actions=True, online=True)
    for o in range(len(s.orders)):
        for rep in ("fixed", "precedence", "andor"):
            acts = s.actions(o, rep)
            assert len(acts) == s.least_actions[rep][o]
            assert sum(a.startswith("mate ") for a in acts) == 3
            assert len(s.actions(o, rep, online=True)) == s.online_actions[rep][o]
    assert s.online_average["andor"] >= s.average["andor"]
    with pytest.raises(ValueError, match="without actions=True"):
        simple_graph.schedule().actions(0, "andor")
    with pytest.raises(ValueError, match="none of fixed, precedence, andor"):
        s.actions(0, "gantt")
    with pytest.raises(IndexError):
        s.actions(24, "andor")


def test_bad_texts_raise_the_commands_message(simple_graph):
    for kwargs, args in [
        ({"orders": "cap,cap"}, ["--orders", "cap,cap"]),
        ({"fixed": "cap|nothing"}, ["--fixed", "cap|nothing"]),
        ({"precedence": "cap-stick <"}, ["--precedence", "cap-stick <"]),
    ]:
        code, _, err = run_cli("schedule", SIMPLE, *args, check=False)
        assert code == 2
        with pytest.raises(asmplan.InputError) as raised:
            simple_graph.schedule(**kwargs)
        assert "asmplan: " + str(raised.value) + "\n" == err
    with pytest.raises(ValueError, match="arms: must be from 2 to 8"):
        simple_graph.schedule(arms=1)


def test_a_product_without_a_plan_has_no_default_sequence(tmp_path):
    # the simple product's meshes without their poses: the cap sits inside the stick
    product = asmplan.import_meshes(SIMPLE + "/meshes", str(tmp_path / "p"))
    s = product.graph().schedule()
    assert not s.solved and s.orders == []
    code, _, err = run_cli("schedule", str(tmp_path / "p"), check=False)
    assert code == 3 and err.rstrip("\n").endswith(": " + s.reason)
    with pytest.raises(RuntimeError, match="no assembly plan for"):
        s.to_json()


def test_a_sequence_and_a_diagram_given_need_no_plan():
    s = asmplan.synthetic("chain:3").graph().schedule(fixed="p1|p2; p1+p2|p3", precedence="p1-p2 < p2-p3")
    assert s.solved and s.fixed_sequence == "p1|p2; p1+p2|p3"
    assert s.precedence_diagram == "p1-p2 < p2-p3"
    assert len(s.orders) == 6


def test_the_schedule_lets_go_of_the_gil_and_ctrl_c_stops_it():
    graph = asmplan.synthetic("star:10").graph()
    assert ticks_while(lambda: graph.schedule(orders="sample:300:1")) > 20

    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        graph.schedule(orders="sample:1000000:1")
    timer.join()
    assert time.monotonic() - start < 10
