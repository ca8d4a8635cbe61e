"""The clutch plugin: registration through its entry point, its two modes, and the benefit of
disconnecting an engine that has closed-throttle drag."""

from __future__ import annotations

import numpy as np
import pytest

import ashev
from ashev.run import run
from ashev.plugins import default_registry


def test_registered_through_the_entry_point_group():
    registry = default_registry()
    assert registry.component_type("clutch").__module__ == "ashev_clutch.clutch"
    assert any(str(d).endswith("ashev_clutch/catalogue") for d in registry.catalogue_dirs)


def test_modes_give_one_speed_engaged_and_no_torque_open():
    model = ashev.assemble(ashev.load_topology("parallel_clutch"))
    assert model.status == "ok"
    status = {combo: s.status for combo, s in model.solutions.items()}
    # Unfuelled means the drag torque; open means none: that combination has no solution.
    assert status == {("fuelled", "engaged"): "ok", ("fuelled", "open"): "ok",
                      ("unfuelled", "engaged"): "ok", ("unfuelled", "open"): "no_solution"}
    drivers = {"fd.shaft.torque": -60.0, "fd.shaft.speed": 150.0, "brake.disc.torque": 0.0, "gb.ratio": 2.0,
               "ice.shaft.torque": 50.0, "ice.shaft.speed": 0.0, "ice.mode": 0.0}
    engaged = model.evaluate({**drivers, "cl.mode": 0.0})
    assert engaged["ice.shaft.speed"] == pytest.approx(engaged["gb.flange_b.speed"])
    assert engaged["cl.flange_a.torque"] == pytest.approx(-engaged["cl.flange_b.torque"]) == pytest.approx(-50.0)
    opened = model.evaluate({**drivers, "cl.mode": 1.0})
    assert opened["ice.shaft.torque"] == 0.0 and opened["cl.flange_b.torque"] == 0.0
    assert opened["ice.shaft.speed"] == 0.0  # free: the engine's speed control (stopped)
    assert opened["gb.flange_b.speed"] == pytest.approx(engaged["gb.flange_b.speed"])


@pytest.fixture
def udds_start(tmp_path):
    path = tmp_path / "udds_start.yaml"
    path.write_text("name: udds_start\ndescription: The first 300 s of UDDS\nsources: [test window]\n"
                    "segments:\n  - {cycle: udds, start_s: 0, end_s: 300}\n")
    return path


def test_disconnecting_a_dragging_engine_saves_fuel(udds_start):
    clutch = run("parallel_clutch", udds_start, grid={"bat.soc": 201})
    spec = ashev.load_topology("parallel_clutch").spec.model_dump()
    del spec["instances"]["cl"]
    spec["nodes"]["rotational"] = [["fd.shaft", "brake.disc", "em.shaft", "gb.flange_a"], ["ice.shaft", "gb.flange_b"]]
    spec["controls"] = {}
    rigid = run(ashev.topology_from_dict(spec), udds_start, grid={"bat.soc": 201})
    assert clutch.status == rigid.status == "pass"
    assert clutch.costs["fuel_g"] < rigid.costs["fuel_g"]
    modes = np.asarray(clutch.series["cl.mode"])
    assert (modes == 1).any() and (modes == 0).any()  # it opens and it closes
