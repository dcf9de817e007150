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
