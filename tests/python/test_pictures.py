"""Pictures from Python: the diagram and its trees, frames and animations,
as the command line draws them, byte for byte."""

import subprocess
import sys

import pytest

import asmplan
from conftest import BINARY, SIMPLE, SOURCE, run_cli


def cli_file(tmp_path, name, *args):
    out = tmp_path / name
    run_cli(*args, "--out", str(out))
    return out.read_bytes()


def test_import_asmplan_leaves_the_renderer_unloaded():
    code = "import sys, asmplan; asmplan.load(%r).graph().best_plan(); print('asmplan._render' in sys.modules)" % SIMPLE
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_the_diagram_is_the_commands(simple_graph, tmp_path):
    picture = simple_graph.diagram("best")
    assert picture.png == cli_file(tmp_path, "best.png", "render", SIMPLE, "--highlight", "best")
    assert picture._repr_png_() == picture.png
    height, width, channels = picture.rgba.shape
    assert channels == 4 and repr(picture) == f"<asmplan.Picture {width}x{height}>"
    assert picture.rgba[0, 0].tolist() == [255, 255, 255, 255]  # the white background
    both = simple_graph.diagram(["best", "release:stick"], width=800, height=600, thumbnails=False)
    assert both.png == cli_file(tmp_path, "both.png", "render", SIMPLE, "--highlight", "best", "--highlight",
                                "release:stick", "--width", "800", "--height", "600", "--no-thumbnails")
    assert simple_graph.diagram(format="dot") == run_cli("render", SIMPLE, "--format", "dot", "--out", "-")[1]
    svg = simple_graph.diagram("best", format="svg", thumbnails=False)
    assert svg == run_cli("render", SIMPLE, "--highlight", "best", "--format", "svg", "--no-thumbnails", "--out", "-")[1]
    picture.save(str(tmp_path / "saved" / "best.png"))
    assert (tmp_path / "saved" / "best.png").read_bytes() == picture.png
    assert [p.name for p in (tmp_path / "saved").iterdir()] == ["best.png"]  # no temporary left


def test_a_plan_draws_its_own_tree(simple_graph, tmp_path):
    plan = simple_graph.best_plan().plans[0]
    ids = ",".join(map(str, plan.hyperarcs))
    assert plan.graph.node_count == simple_graph.node_count
    assert plan.diagram().png == cli_file(tmp_path, "tree.png", "render", SIMPLE, "--tree", "tree:" + ids)
    assert plan._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"


def test_frames_and_animations_are_the_commands(simple_graph, tmp_path):
    frame = simple_graph.frame(2.0, width=320, height=180)
    assert frame.png == cli_file(tmp_path, "f.png", "animate", SIMPLE, "--at", "2", "--width", "320", "--height", "180")
    assert frame.rgba.shape == (180, 320, 4)
    release = simple_graph.frame(plan="release:stick", width=320, height=180)
    assert release.png == cli_file(tmp_path, "r.png", "animate", SIMPLE, "--plan", "release:stick", "--width", "320",
                                   "--height", "180")
    out = tmp_path / "best.gif"
    made = simple_graph.animate(str(out), width=160, height=90, fps=5)
    assert made["codec"] == "gif" and made["frames"] == int(made["seconds"] * 5) + 1
    assert out.read_bytes()[:6] == b"GIF89a"
    assert out.read_bytes() == cli_file(tmp_path, "cli.gif", "animate", SIMPLE, "--width", "160", "--height", "90",
                                        "--fps", "5")
    frames = simple_graph.animate(str(tmp_path / "frames") + "/", width=160, height=90, fps=2)
    assert len(list((tmp_path / "frames").iterdir())) == frames["frames"]


def test_bad_pictures_raise_the_commands_messages(simple_graph, tmp_path):
    code, _, err = run_cli("render", SIMPLE, "--highlight", "release:nothing", "--out", str(tmp_path / "x.png"), check=False)
    assert code == 2
    with pytest.raises(asmplan.InputError) as raised:
        simple_graph.diagram("release:nothing")
    assert "asmplan: " + str(raised.value) + "\n" == err
    with pytest.raises(ValueError, match="none of png, svg, dot"):
        simple_graph.diagram(format="jpg")
    with pytest.raises(asmplan.InputError, match="an MP4 .* needs an even width and height"):
        simple_graph.animate(str(tmp_path / "odd.mp4"), width=161, height=90)
    with pytest.raises(asmplan.InputError, match="no geometry"):
        asmplan.synthetic("chain:3").graph().frame()
    with pytest.raises(ValueError, match="at: from 0"):
        simple_graph.frame(1000.0, width=160, height=90)
    assert not (tmp_path / "odd.mp4").exists()
