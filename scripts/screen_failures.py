"""Why topologies failed a screening stage: for each failed topology, at the sizes its search
ended on, the limit whose removal alone would restore the most of its missing steps.

    python scripts/screen_failures.py STORE.db STAGE [--plan NAME] [--class CLASS]

Prints the count of failures per binding limit ("several limits at once" where no single
limit's removal restores a step).
"""

from __future__ import annotations

import argparse
import collections

import numpy as np

from ashev.assembly import assemble
from ashev.cycles import load_cycle
from ashev.screen import stage_settings, stage_topology
from ashev.store import Store
from ashev.table import build_table, grid_settings


def binding_limit(model, table) -> str:
    """The limit whose removal alone makes the most infeasible steps feasible."""
    bad = table.infeasible_steps()
    values = {name: table.exogenous[name][bad, None] for name in model.exogenous}
    for name, array in table.control_values.items():
        values[name] = array if array.shape[0] == 1 else array[bad]
    with np.errstate(all="ignore"):
        out = model.evaluate(values)
        finite = np.ones((bad.size, table.combinations.shape[0]), dtype=bool)
        for name in model.variables:
            finite &= np.isfinite(out[name])
        passed = {
            component.dotted(limit.name): np.asarray(limit.margin(*(out[component.dotted(i)] for i in limit.inputs))) >= 0
            for component in model.topology.instances.values() for limit in component.limits()
        }
    restored = {}
    for skipped in passed:
        ok = finite.copy()
        for name, mask in passed.items():
            if name != skipped:
                ok &= mask
        restored[skipped] = int(ok.any(axis=1).sum())
    best = max(restored, key=restored.get)
    return best if restored[best] else "several limits at once"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("store")
    parser.add_argument("stage")
    parser.add_argument("--plan", default="thesis")
    parser.add_argument("--class", dest="klass", default=None)
    args = parser.parse_args()
    store = Store(args.store)
    record = store.get_plan(args.plan)
    rows = [r for r in store.stage_rows(args.plan) if r["stage"] == args.stage and not r["passed"]]
    store.close()
    settings = stage_settings(args.plan, record, args.stage)
    if settings is None:
        raise SystemExit(f"{args.store}: plan {args.plan!r} is neither stored nor shipped")
    space, stage = settings
    cycle = load_cycle(stage.cycle)
    tally = collections.Counter()
    for row in rows:
        if row["status"] != "missing_entries" or (args.klass and row["class"] != args.klass):
            continue
        model = assemble(stage_topology(space, row["genome"], row["scales"], stage))
        table = build_table(model, cycle, grid_settings(stage.controls, model, skip_unknown=True))
        tally[binding_limit(model, table)] += 1
    print(f"{sum(tally.values())} failed with missing entries on stage {args.stage}")
    for limit, count in tally.most_common():
        print(f"  {count:>4}  {limit}")


if __name__ == "__main__":
    main()
