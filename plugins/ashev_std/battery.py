"""Battery (thesis section 3.1.7).

One electrical port. The bus it sits on works at a nominal voltage, a property of the
electrical node; the battery only supplies the default (``nominal_voltage_v``), so two storages
can share one bus. It has no terminal equation: its current is whatever the bus needs. Its
state of charge is a state: ``SOC -= I * dt / (3600 * Q)``, with the current positive on
discharge (power delivered to the bus).
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ashev import Component, ComponentParameters, Limit, Port, State, hookimpl


class BatteryParameters(ComponentParameters):
    capacity_ah: float = Field(gt=0)
    nominal_voltage_v: float = Field(gt=0)
    max_discharge_power_kw: float = Field(gt=0)
    max_charge_power_kw: float = Field(gt=0)
    mass_kg: float = Field(ge=0)


class Battery(Component):
    type_name = "battery"
    description = "Battery on a bus at its nominal voltage; state of charge as a state"
    Parameters = BatteryParameters
    ports = (Port("terminal", "electrical", "pack terminal", nominal_across="nominal_voltage_v"),)

    def capacity_ah(self) -> float:
        return self.parameters.capacity_ah * self.scale

    def soc_transition(self, soc, dt_s, current):
        return soc - np.asarray(current) * dt_s / (3600.0 * self.capacity_ah())

    def states(self):
        return [State("soc", "-", 0.4, 0.8, 0.6, 0.6, ("terminal.current",), self.soc_transition, "state of charge")]

    def limits(self):
        p = self.parameters

        def power(i, v):
            delivered = i * v
            return np.minimum(p.max_discharge_power_kw * 1e3 * self.scale - delivered,
                              delivered + p.max_charge_power_kw * 1e3 * self.scale)

        return [Limit("power", ("terminal.current", "terminal.voltage"), power)]

    def mass_kg(self) -> float:
        return self.parameters.mass_kg * self.scale


@hookimpl
def ashev_component_types():
    return [Battery]
