"""Internal combustion engine (thesis section 3.1.3).

One rotational port. Its torque and speed are the preferred control candidates after a gear
(the thesis's driver list, eq. 4.23). The fuel rate is an explicit output of torque and speed;
no fuel is burnt at zero torque.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ashev import Component, ComponentParameters, Control, Cost, Limit, Output, Port, hookimpl


class EngineParameters(ComponentParameters):
    max_power_kw: float = Field(gt=0)
    max_torque_nm: float = Field(gt=0)
    max_speed_rad_s: float = Field(gt=0)
    bsfc_g_per_kwh: float = Field(gt=0, description="constant brake-specific fuel consumption")
    lhv_kj_per_g: float = Field(42.6, gt=0)
    mass_kg: float = Field(ge=0)


class Engine(Component):
    type_name = "engine"
    description = "Internal combustion engine: fuel rate from torque and speed"
    Parameters = EngineParameters
    ports = (Port("shaft", "rotational", "crankshaft"),)

    def fuel_rate(self, torque, speed):
        """Fuel mass flow [g/s]; scaled as S * mdot(torque / S, speed)."""
        power_w = np.maximum(torque, 0.0) * np.maximum(speed, 0.0)
        return power_w * self.parameters.bsfc_g_per_kwh / 3.6e6

    def max_torque(self, speed):
        p = self.parameters
        power_limited = np.divide(p.max_power_kw * 1e3, np.maximum(np.abs(speed), 1e-9))
        return self.scale * np.minimum(p.max_torque_nm, power_limited)

    def outputs(self):
        return [Output("fuel_rate", ("shaft.torque", "shaft.speed"), self.fuel_rate, "g/s", "fuel mass flow")]

    def controls(self):
        p = self.parameters
        return [
            Control("shaft.torque", priority=20, lower=0.0, upper=p.max_torque_nm * self.scale, points=21),
            Control("shaft.speed", priority=21, lower=0.0, upper=p.max_speed_rad_s, points=21),
        ]

    def limits(self):
        p = self.parameters
        return [
            Limit("torque", ("shaft.torque", "shaft.speed"), lambda t, w: np.minimum(t, self.max_torque(w) - t)),
            Limit("speed", ("shaft.speed",), lambda w: np.minimum(w, p.max_speed_rad_s - w)),
        ]

    def costs(self):
        return [Cost("fuel", "g", "fuel_rate", "fuel burnt")]

    def mass_kg(self) -> float:
        return self.parameters.mass_kg * self.scale


@hookimpl
def ashev_component_types():
    return [Engine]
