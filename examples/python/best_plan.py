#!/usr/bin/env python3
"""The best assembly plans of a product, from Python: its AND/OR graph, the
exact counts, every optimal plan with its steps, and the cheapest way to
release one part for a repair.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/best_plan.py assets/products/simple [PART]
"""

import sys

import asmplan


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        product = asmplan.load(argv[1])
    except asmplan.InputError as e:
        print(f"asmplan: {e}", file=sys.stderr)
        return 2
    graph = product.graph()
    counts = graph.counts()
    print(f"{product.name}: {len(product)} parts, {counts['nodes']} subassemblies, "
          f"{counts['hyperarcs']} hyperarcs, {counts['trees']} plans")
    best = graph.best_plan(all=True)
    if not best:
        print(f"no plan: {best.reason}")
        return 3
    print(f"best cost {best.cost}, {best.optimal_plans} optimal plans")
    for k, plan in enumerate(best.plans, 1):
        print(f"plan {k}:")
        for step in plan.steps:
            print(f"  level {step.level}: {step} ({step.operation}, weight {step.weight})")
    part = argv[2] if len(argv) == 3 else product.part_names[1]
    repair = graph.release(part)
    print(f"releasing {part} costs {repair.cost}:")
    for step in repair.plans[0].steps:
        print(f"  {step}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
