"""asmplan: the AND/OR graph of every assembly plan of a product, its exact
counts and its searches (best plan, repair, recovery), from Python.

    import asmplan
    product = asmplan.load("assets/products/simple")
    graph = product.graph()
    graph.counts()["trees"]        # exact, a Python int
    best = graph.best_plan(all=True)
    best.cost, best.plans[0].steps
    best.to_json()                 # as `asmplan plan PRODUCT --json --all`
    graph.schedule().average       # the workstation's least actions, all 24 arrival orders

See docs/python.md.
"""

from ._asmplan import (
    __version__,
    Graph,
    InputError,
    Liaison,
    LimitError,
    Part,
    Plan,
    PlanResult,
    Product,
    Schedule,
    StateGraph,
    Step,
    import_meshes,
    load,
    synthetic,
)

__all__ = [
    "Graph",
    "InputError",
    "Liaison",
    "LimitError",
    "Part",
    "Plan",
    "PlanResult",
    "Product",
    "Schedule",
    "StateGraph",
    "Step",
    "import_meshes",
    "load",
    "synthetic",
]


# Pictures: the renderer is a second extension, loaded at the first picture
# (it brings OSG, OSMesa and Graphviz: a quarter of a second). Its libraries
# join the global scope, where OSG looks its GL functions up: they must be
# OSMesa's.
_renderer = None


def _pictures():
    global _renderer
    if _renderer is None:
        import os
        import sys

        flags = sys.getdlopenflags()
        sys.setdlopenflags(flags | os.RTLD_GLOBAL)
        try:
            import importlib

            module = importlib.import_module(__name__ + "._render")
        finally:
            sys.setdlopenflags(flags)
        _renderer = module
    return _renderer


class Picture:
    """A rendered picture: its PNG bytes (`png`), its pixels as a NumPy
    array of height x width x 4 bytes (`rgba`), save(path); shown inline in
    Jupyter."""

    def __init__(self, png, draw_rgba):
        self.png = png
        self._draw_rgba = draw_rgba
        self._rgba = None

    @property
    def rgba(self):
        if self._rgba is None:
            self._rgba = self._draw_rgba()
        return self._rgba

    def _repr_png_(self):
        return self.png

    def save(self, path):
        """Writes the PNG under a temporary name beside `path`, then renames it."""
        import os
        import tempfile

        folder = os.path.dirname(os.path.abspath(path))
        os.makedirs(folder, exist_ok=True)
        fd, temporary = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".")
        try:
            with os.fdopen(fd, "wb") as out:
                out.write(self.png)
            os.replace(temporary, path)
        except BaseException:
            os.unlink(temporary)
            raise

    def __repr__(self):
        import struct

        width, height = struct.unpack(">II", self.png[16:24])
        return f"<asmplan.Picture {width}x{height}>"


def _diagram(graph, highlight=(), tree="", *, width=0, height=0, antialias=2, thumbnails=True,
             fit_thumbnails=False, full=False, title="", format="png"):
    """The AND/OR diagram, as `asmplan render` draws it: highlight takes the
    command's --highlight specs ("best", "release:a+b", "recover:a+b,c",
    "tree:IDS"), tree one --tree spec (that plan alone). A Picture for PNG;
    the text for format="svg" or "dot"."""
    if isinstance(highlight, str):
        highlight = [highlight]
    args = (graph, list(highlight), tree, width, height, antialias, thumbnails, fit_thumbnails, full, title)
    if format != "png":
        return _pictures().diagram(*args, format).decode()
    return Picture(_pictures().diagram(*args, "png"), lambda: _pictures().diagram_rgba(*args))


def _plan_diagram(plan, **options):
    """This plan alone, as `asmplan render --tree tree:IDS` draws it."""
    return _diagram(plan.graph, tree="tree:" + ",".join(map(str, plan.hyperarcs)), **options)


def _animate(graph, out, plan="best", *, width=1280, height=720, fps=30, duration_scale=1.0, antialias=2,
             orbit=False, layout="3d", overlay=True):
    """Plays a plan on the 3D product into a file, headless, as `asmplan
    animate` does: out ends in .mp4 (H.264) or .gif, or names a folder of
    PNG frames; plan is "best", "N" (the N-th cheapest), "release:PART",
    "recover:CONFIG" or "tree:IDS". Written under a temporary name, then
    renamed; Ctrl-C stops it and leaves nothing. Returns frames, seconds
    and codec."""
    return _pictures().animate(graph, str(out), plan, width, height, fps, duration_scale, antialias, orbit, layout,
                               overlay)


def _frame(graph, at=None, plan="best", *, width=1280, height=720, antialias=2, orbit=False, layout="3d",
           overlay=True):
    """One frame of the animation of a plan (at: seconds, default its end), a Picture."""
    args = (graph, at, plan, width, height, antialias, orbit, layout, overlay)
    return Picture(_pictures().frame(*args), lambda: _pictures().frame_rgba(*args))


Graph.diagram = _diagram
Graph.animate = _animate
Graph.frame = _frame
Plan.diagram = _plan_diagram
Plan._repr_png_ = lambda plan: plan.diagram().png
__all__.append("Picture")
