"""Vehicle dynamics and the vehicle state lookup table."""

from __future__ import annotations

import json

import numpy as np
import pytest

import ashev
from ashev.cli import main
from ashev.cycles import load_cycle
from ashev.errors import InputError
from ashev.table import build_table, grid_settings

from support import TOPOLOGIES


class Trace:
    def __init__(self, speeds, grade=0.0):
        self.name = "trace"
        self.speed_m_per_s = np.asarray(speeds, dtype=float)
        self.grade = np.full(len(speeds), grade)
        self.dt_s = 1.0


def test_longitudinal_dynamics_by_hand():
    fd = ashev.load_topology("powersplit").instances["fd"]
    m = 1400.0
    speeds = [10.0, 12.0]  # one step accelerating at 2 m/s2, mean speed 11 m/s, 3 % grade
    torque, speed = fd.wheel_demand(Trace(speeds, 0.03), m)
    alpha = np.arctan(0.03)
    force = (m * 1.05 * 2.0 + 0.5 * 1.2 * 1.746 * 0.3 * 11**2
             + 0.015 * m * 9.81 * np.cos(alpha) + m * 9.81 * np.sin(alpha))
    assert float(torque[0]) == pytest.approx(force * 0.287)
    assert float(speed[0]) == pytest.approx(11 / 0.287)
    shaft = fd.compute_exogenous(Trace(speeds, 0.03), m)
    # Traction: the powertrain supplies the wheel power plus the 3 % loss.
    assert float(shaft["shaft.torque"][0]) == pytest.approx(-force * 0.287 / (0.97 * 3.93))
    assert float(shaft["shaft.speed"][0]) == pytest.approx(11 / 0.287 * 3.93)


def test_braking_energy_is_reduced_by_the_final_drive_loss():
    fd = ashev.load_topology("powersplit").instances["fd"]
    trace = Trace([20.0, 17.0])
    wheel_torque, wheel_speed = fd.wheel_demand(trace, 1400.0)
    shaft = fd.compute_exogenous(trace, 1400.0)
    wheel_power = float(wheel_torque[0] * wheel_speed[0])
    shaft_power = float(shaft["shaft.torque"][0] * shaft["shaft.speed"][0])
    assert wheel_power < 0 < shaft_power  # braking: the final drive delivers power to its node
    assert shaft_power == pytest.approx(-0.97 * wheel_power)


def test_standstill_needs_no_torque():
    fd = ashev.load_topology("powersplit").instances["fd"]
    shaft = fd.compute_exogenous(Trace([0.0, 0.0, 0.0]), 1400.0)
    assert np.all(shaft["shaft.torque"] == 0) and np.all(shaft["shaft.speed"] == 0)


@pytest.mark.parametrize("path", TOPOLOGIES, ids=lambda p: p.stem)
def test_shipped_topologies_have_no_infeasible_step_on_hwfet(path):
    model = ashev.assemble(ashev.load_topology(path))
    table = build_table(model, load_cycle("hwfet"))
    assert table.steps == 765
    assert table.infeasible_steps().size == 0
    assert 0 < table.feasible_fraction < 1


def test_pure_electric_acceleration_draws_battery_power():
    model = ashev.assemble(ashev.load_topology("powersplit"))
    cycle = Trace([5.0, 5.5])  # accelerating at 0.5 m/s2 from 18 km/h
    table = build_table(model, cycle)
    engine_off = (table.control_values["ice.shaft.torque"][0] == 0) & (table.control_values["ice.shaft.speed"][0] == 0)
    no_brake = table.combinations[:, table.controls.index("brake.disc.torque")] == 0
    k = np.flatnonzero(engine_off & no_brake & table.feasible[0])
    assert k.size == 1
    inputs = table.state_inputs["bat.soc"]
    power = inputs["bat.terminal.current"][0, k] * inputs["bat.terminal.voltage"][0, k]
    assert float(power[0]) > 0  # the battery discharges: it delivers power to the bus
    assert float(table.costs["ice.fuel"][0, k[0]]) == 0.0


def test_control_grids_come_from_plugins_and_the_topology(write_yaml):
    from pathlib import Path

    text = Path(ashev.load_topology("powersplit").source).read_text()
    path = write_yaml(text + "controls:\n  ice.shaft.torque: 11\n  ice.shaft.speed: {points: 6, upper: 400}\n")
    topology = ashev.load_topology(path)
    model = ashev.assemble(topology)
    grids = grid_settings(topology.spec.controls, model, file=topology.source)
    table = build_table(model, load_cycle("hwfet"), grids)
    assert table.n_combinations == 3 * 11 * 6
    assert np.isclose(table.control_values["ice.shaft.speed"].max(), 400.0)
    with pytest.raises(InputError, match="controls.ice.torque"):
        grid_settings({"ice.torque": 5}, model, file=str(path))
    with pytest.raises(InputError, match="discrete"):
        grid_settings({"gb.ratio": 3}, ashev.assemble(ashev.load_topology("parallel")))


def test_table_command_reports_the_documented_keys(capsys):
    assert main(["table", "powersplit", "--cycle", "hwfet", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["steps"] == 765 and report["controls"] >= 1000
    assert isinstance(report["controls"], int) and isinstance(report["infeasible_steps"], int)
    assert 0 < report["feasible_fraction"] < 1 and report["build_s"] > 0


def test_a_cycle_beyond_the_components_has_infeasible_steps():
    model = ashev.assemble(ashev.load_topology("series"))
    table = build_table(model, Trace([0.0, 8.0, 16.0]))  # 8 m/s2: far past 50 kW
    assert table.infeasible_steps().size >= 1
