"""Electric motor/generator (thesis section 3.1.4): one type for the large motor and the
small generator.

Ports ``shaft`` (rotational) and ``terminal`` (electrical). The electrical power it takes from
its terminal is an explicit output of shaft torque and speed: ``tau*omega / eta`` when motoring
and ``tau*omega * eta`` when generating, so losses always cost energy (eq. 3.10 as printed,
``eta * tau * omega`` in both quadrants, would let a motor draw less than it delivers). The
terminal equation is ``I * V + P = 0`` (eq. 3.11 with the sign convention: the power delivered
to the bus is ``-P``).
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ashev import Component, ComponentParameters, Control, Limit, Output, Port, hookimpl


class ElectricMachineParameters(ComponentParameters):
    max_power_kw: float = Field(gt=0)
    max_torque_nm: float = Field(gt=0)
    max_speed_rad_s: float = Field(gt=0)
    efficiency: float = Field(gt=0, le=1, description="constant efficiency in both quadrants")
    mass_kg: float = Field(ge=0)


class ElectricMachine(Component):
    type_name = "electric_machine"
    description = "Electric motor/generator: electrical power from shaft torque and speed"
    Parameters = ElectricMachineParameters
    ports = (
        Port("shaft", "rotational", "rotor shaft"),
        Port("terminal", "electrical", "DC terminal of machine and inverter"),
    )

    def electrical_power(self, torque, speed):
        """Power drawn from the terminal [W]: positive motoring, negative generating."""
        mech = np.asarray(torque, dtype=float) * np.asarray(speed, dtype=float)
        eta = self.parameters.efficiency
        return np.where(mech > 0, mech / eta, mech * eta)

    def equations(self, mode=None):
        return [self.var("terminal.current") * self.var("terminal.voltage") + self.var("electrical_power")]

    def outputs(self):
        return [
            Output(
                "electrical_power", ("shaft.torque", "shaft.speed"), self.electrical_power, "W",
                "electrical power taken from the terminal (negative when generating)",
            )
        ]

    def controls(self):
        p = self.parameters
        t = p.max_torque_nm * self.scale
        return [
            Control("shaft.torque", priority=30, lower=-t, upper=t, points=21),
            Control("shaft.speed", priority=31, lower=-p.max_speed_rad_s, upper=p.max_speed_rad_s, points=21),
        ]

    def limits(self):
        p = self.parameters

        def torque(t, w):
            power_limited = p.max_power_kw * 1e3 * self.scale / np.maximum(np.abs(w), 1e-9)
            return np.minimum(p.max_torque_nm * self.scale, power_limited) - np.abs(t)

        return [
            Limit("torque", ("shaft.torque", "shaft.speed"), torque),
            Limit("speed", ("shaft.speed",), lambda w: p.max_speed_rad_s - np.abs(w)),
        ]

    def mass_kg(self) -> float:
        return self.parameters.mass_kg * self.scale


@hookimpl
def ashev_component_types():
    return [ElectricMachine]
