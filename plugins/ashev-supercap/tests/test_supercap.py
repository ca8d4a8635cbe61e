"""The supercapacitor plugin: registration through its entry point, its equivalent circuit,
and the two-state dynamic programme it brings about, against exhaustive enumeration."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

import ashev
from ashev import cli
from ashev.cycles import load_cycle
from ashev.dp import DPOptions, all_state_specs, solve
from ashev.dp_grid import GridProblem
from ashev.plugins import default_registry
from ashev.run import run, state_penalty_weights
from ashev.table import build_table, grid_settings


def test_registered_through_the_entry_point_group():
    registry = default_registry()
    assert registry.component_type("supercapacitor").__module__ == "ashev_supercap.supercap"
    assert any(str(d).endswith("ashev_supercap/topologies") for d in registry.topology_dirs)


def test_converter_and_resistance_losses_always_cost_energy():
    cap = ashev.load_topology("parallel_supercap").instances["cap"]
    rng = np.random.default_rng(0)
    voltage = rng.uniform(72.0, 144.0, 500)
    bus_power = rng.uniform(-20e3, 20e3, 500)
    after = cap.transition(voltage, 1.0, bus_power / 201.6, 201.6)
    released = cap.stored_energy_j(voltage) - cap.stored_energy_j(after)  # energy out of the capacitor
    ok = np.isfinite(after)
    assert ok.mean() > 0.99
    # Discharging, the capacitor gives more than the bus gets; charging, it keeps less.
    assert np.all(released[ok] >= bus_power[ok] - 1e-6)
    assert np.all(np.sign(after[ok] - voltage[ok]) == -np.sign(bus_power[ok]))


@pytest.fixture
def window(tmp_path):
    def make(start, end):
        path = tmp_path / f"udds_{start}_{end}.yaml"
        path.write_text(f"name: udds_{start}_{end}\ndescription: A window of UDDS\nsources: [test window]\n"
                        f"segments:\n  - {{cycle: udds, start_s: {start}, end_s: {end}}}\n")
        return path
    return make


def test_two_state_programme_matches_exhaustive_enumeration(window):
    # Five steps of an acceleration, coarse controls: every sequence can be enumerated.
    topology = ashev.load_topology("parallel_supercap")
    model = ashev.assemble(topology)
    grids = grid_settings({"ice.shaft.torque": 3, "cap.terminal.current": 5}, model)
    table = build_table(model, load_cycle(window(22, 27)), grids)
    options = DPOptions(grid={"bat.soc": 401, "cap.voltage": 201}, tolerances={"bat.soc": 5e-4, "cap.voltage": 1.0},
                        terminal_weight=state_penalty_weights(model))
    solution = solve(table, options)
    problem = GridProblem(table, options, *all_state_specs(table, options))

    # Every sequence of (merged, exact) step controls, with the exact transitions.
    x = [np.array([spec.initial]) for spec in problem.conts]
    cost = np.zeros(1)
    for step in problem.steps:
        nxt = problem.next_states(step, x)  # (states, sequences so far, controls)
        ok = np.all(np.isfinite(nxt), axis=0)
        for d, spec in enumerate(problem.conts):
            ok &= (nxt[d] >= spec.state.lower) & (nxt[d] <= spec.state.upper)
        s, k = np.nonzero(ok)
        x = [nxt[d][s, k] for d in range(len(x))]
        cost = cost[s] + step.cost[k]
    inside = np.all([np.abs(x[d] - spec.target) <= spec.tolerance for d, spec in enumerate(problem.conts)], axis=0)
    assert cost.size > 10_000 and inside.any() and not inside.all()
    best = cost[inside].min()
    assert solution.status == "ok"
    assert all(abs(solution.states[s.name][-1] - s.target) <= s.tolerance + 1e-9 for s in problem.conts)
    assert best - 1e-9 <= solution.cost <= best * 1.005


def test_example_topology_runs_and_the_capacitor_saves_fuel(window, tmp_path):
    cycle = window(0, 300)
    out, series = tmp_path / "result.json", tmp_path / "series.csv"
    assert cli.main(["run", "parallel_supercap", "--cycle", str(cycle), "--json", str(out), "--csv", str(series)]) == 0
    with_cap = json.loads(out.read_text())
    spec = ashev.load_topology("parallel_supercap").spec.model_dump()
    del spec["instances"]["cap"]
    spec["nodes"]["electrical"] = [{"name": "bus", "ports": ["em.terminal", "bat.terminal"]}]
    spec["dp"] = {"grid": {"bat.soc": 201}}
    without = run(ashev.topology_from_dict(spec), cycle)
    assert with_cap["status"] == without.status == "pass"
    assert set(with_cap["states"]) == {"bat.soc", "cap.voltage"}
    assert with_cap["costs"]["fuel_g"] < without.costs["fuel_g"]
    with open(series, newline="") as handle:
        voltage = np.array([float(row["cap.voltage"]) for row in csv.DictReader(handle)])
    assert voltage.max() - voltage.min() > 5.0  # the capacitor is used, not just carried
