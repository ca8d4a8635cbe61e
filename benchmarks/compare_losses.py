"""Fuel with and without mechanical losses on PNGV + HWFET (issue: mechanical losses).

The shipped reference topologies (parallel, series, powersplit) at their catalogue sizes, and
the three best genomes of the thesis screening at the sizes its stage 4 found (taken from a
run of ``ashev screen thesis``; see docs/screening.md), each run lossless (the thesis's
models, every efficiency 1) and with a 0.97 gearbox and a 0.98 planetary mesh (the final
drive keeps its 0.97 in both). Grids as the thesis plan's stage 4.

    python benchmarks/compare_losses.py [--cycle hwfet]
"""

from __future__ import annotations

import ashev
from ashev.genome import load_space, topology_dict
from ashev.run import run

CYCLE = "pngv_hwfet"
GRID = {"bat.soc": 1001}
CONTROLS = {"ice.shaft.torque": 34, "ice.shaft.speed": 7}
EFFICIENCY = {"gearbox": 0.97, "planetary_gear_set": 0.98}
# Stage-4 optima of `ashev screen thesis` (2026-12-13): genome -> scale factors.
SCREENED = {
    "100000001011010000000101000000000110111": {"bat": 2.0, "em": 0.5, "gb": 0.75, "gen": 1.125, "ice": 1.0},
    "100000010010110000001001000000000101111": {"bat": 2.0, "em": 0.25, "gb": 0.375, "gen": 1.5, "ice": 1.125},
    "100010000011000001000101000000000110111": {"bat": 1.75, "em": 0.375, "gb": 0.875, "gen": 1.0, "ice": 1.125},
}


def variants():
    for name in ("parallel", "series", "powersplit"):
        yield name, ashev.load_topology(name).spec.model_dump()
    space = load_space("thesis")
    for genome, scales in SCREENED.items():
        spec = topology_dict(space, genome)
        for instance, factor in scales.items():
            spec["instances"][instance]["scale"] = factor
        yield genome, spec


def with_losses(spec: dict, lossy: bool) -> dict:
    spec = {**spec, "instances": {k: dict(v) for k, v in spec["instances"].items()}, "controls": CONTROLS}
    if lossy:
        types = {name: c.type_name for name, c in ashev.topology_from_dict(spec).instances.items()}
        for name, entry in spec["instances"].items():
            if types[name] in EFFICIENCY:
                entry["overrides"] = {**(entry.get("overrides") or {}), "efficiency": EFFICIENCY[types[name]]}
    return spec


def main() -> None:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycle", default=CYCLE)
    cycle = parser.parse_args().cycle
    rows = []
    for label, spec in variants():
        fuel = {}
        for lossy in (False, True):
            topology = ashev.topology_from_dict(with_losses(spec, lossy), source=label)
            result = run(topology, cycle, grid=GRID, skip_unknown_controls=True)
            fuel[lossy] = (result.status, result.score, result.costs.get("fuel_g"))
        rows.append((label, fuel))
        print(f"{label}: lossless {fuel[False][0]} {fuel[False][1]:.1f} | with losses {fuel[True][0]} {fuel[True][1]:.1f}",
              flush=True)
    for lossy in (False, True):
        ranked = sorted(rows, key=lambda r: r[1][lossy][1])
        print(("with losses" if lossy else "lossless") + " ranking: " + ", ".join(r[0][:12] for r in ranked))


if __name__ == "__main__":
    main()
