"""Property tests over every shipped topology at random driver values."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ashev
from ashev.domains import DOMAINS

from support import TOPOLOGIES

# Components whose ports only exchange mechanical power, without losses in these models.
LOSSLESS_TRANSMISSIONS = {"planetary_gear_set", "gearbox"}

values = st.floats(min_value=-600.0, max_value=600.0, allow_nan=False)
fractions = st.floats(min_value=0.0, max_value=1.0)


def port_powers(model, out):
    """Power each port delivers to its node, by domain."""
    powers = {domain: [] for domain in DOMAINS}
    for component in model.topology.instances.values():
        for port in component.ports:
            through, across = (component.dotted(v) for v in component.port_variables(port.name))
            powers[port.domain].append((component, out[through] * out[across]))
    return powers


def random_drivers(model, draw):
    exogenous = {name: draw(values) for name in model.exogenous}
    drivers = dict(exogenous)
    for name, spec in model.control_specs().items():
        if spec.discrete:
            u = draw(st.integers(0, len(spec.choices) - 1))
        else:
            u = draw(fractions)
        drivers[name] = model.control_value(name, u, exogenous)
    for name in model.controls:
        drivers.setdefault(name, draw(values))
    return drivers


@pytest.fixture(scope="module", params=[p.stem for p in TOPOLOGIES])
def model(request):
    m = ashev.assemble(ashev.load_topology(request.param))
    assert m.status == "ok"
    return m


@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_power_balances(model, data):
    out = model.evaluate(random_drivers(model, data.draw))
    scale = 1.0 + max(abs(float(out[v])) for v in model.variables) ** 2
    for domain, entries in port_powers(model, out).items():
        total = sum(float(p) for _, p in entries)
        assert abs(total) <= 1e-9 * scale, f"{domain} power does not balance: {total}"
    for component in model.topology.instances.values():
        powers = [float(p) for c, ps in port_powers(model, out).items() for owner, p in ps if owner is component]
        if component.type_name in LOSSLESS_TRANSMISSIONS:
            assert abs(sum(powers)) <= 1e-9 * scale, f"{component.name} creates or loses power"
        if component.type_name == "brake":
            assert powers[0] <= 1e-12 * scale, "the brake delivered power"


def test_brake_absorbs_a_fraction_of_the_braking_demand():
    model = ashev.assemble(ashev.load_topology("powersplit"))
    braking = {"fd.shaft.torque": 120.0, "fd.shaft.speed": 40.0}
    traction = {"fd.shaft.torque": -120.0, "fd.shaft.speed": 40.0}
    assert np.allclose(model.control_value("brake.disc.torque", [0, 0.5, 1], braking), [0, -60, -120])
    assert np.allclose(model.control_value("brake.disc.torque", [0, 0.5, 1], traction), 0.0)


def lossy(name: str, overrides: dict):
    """A shipped topology with efficiencies below 1 on some of its transmissions."""
    spec = ashev.load_topology(name).spec.model_dump()
    for instance, values in overrides.items():
        entry = spec["instances"][instance]
        entry["overrides"] = {**(entry.get("overrides") or {}), **values}
    return ashev.assemble(ashev.topology_from_dict(spec))


@pytest.mark.parametrize("name, overrides", [
    ("parallel", {"gb": {"efficiency": 0.95}}),
    ("powersplit", {"psd": {"efficiency": 0.97}}),
])
def test_lossy_transmissions_never_deliver_more_than_they_receive(name, overrides):
    model = lossy(name, overrides)
    rng = np.random.default_rng(42)
    n = 4000
    exogenous = {e: rng.uniform(-600.0, 600.0, n) for e in model.exogenous}
    drivers = dict(exogenous)
    for control, spec in model.control_specs().items():
        u = rng.integers(0, len(spec.choices), n) if spec.discrete else rng.uniform(0.0, 1.0, n)
        drivers[control] = model.control_value(control, u, exogenous)
    with np.errstate(all="ignore"):
        out = model.evaluate(drivers)
    powers = port_powers(model, out)
    for instance in overrides:
        component = model.topology.instances[instance]
        assert component.modes, "an efficiency below 1 gives the transmission its flow modes"
        flow = next(limit for limit in component.limits() if limit.name == "flow")
        admitted = np.asarray(flow.margin(*(out[component.dotted(i)] for i in flow.inputs))) >= 0
        delivered = sum(p for ps in powers.values() for owner, p in ps if owner is component)
        scale = 1.0 + sum(np.abs(p) for ps in powers.values() for owner, p in ps if owner is component)
        ok = admitted & np.isfinite(delivered)
        mode = out[component.dotted("mode")]
        assert (ok & (mode == 0)).sum() > 100 and (ok & (mode == 1)).sum() > 100  # both directions
        assert np.all(delivered[ok] <= 1e-9 * scale[ok])  # output power <= input power
        assert np.all(delivered[ok & (scale > 10.0)] < 0)  # and a loss whenever power flows
        # The excluded points are those whose mode contradicts the actual flow.
        assert (~admitted & np.isfinite(delivered)).any()
