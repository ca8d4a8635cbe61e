"""Discrete gearbox, thesis eq. 3.12, lossless; the gear ratio is a control.

    tau_b = -tau_a / R        omega_b = R omega_a

``ratio`` is the component's own variable and a required discrete control whose choices are
the ratio set times the scale factor (Table 3.1: ratios scale, mass does not).
"""

from __future__ import annotations

from pydantic import Field, field_validator

import numpy as np

from ashev import Component, ComponentParameters, Control, Port, State, hookimpl


class GearboxParameters(ComponentParameters):
    ratios: tuple[float, ...]
    mass_kg: float = Field(ge=0)
    shift_limit: int | None = Field(None, ge=1, description="most gears changed per step; makes the gear a state")

    @field_validator("ratios")
    @classmethod
    def _positive(cls, ratios):
        if not ratios or any(r <= 0 for r in ratios):
            raise ValueError("ratios must be a non-empty list of positive numbers")
        return ratios


class Gearbox(Component):
    type_name = "gearbox"
    description = "Discrete gearbox, lossless (thesis eq. 3.12); gear ratio as a control"
    Parameters = GearboxParameters
    ports = (
        Port("flange_a", "rotational", "low-speed side for ratios above 1"),
        Port("flange_b", "rotational", "turns at ratio times the speed of flange_a"),
    )
    variables = ("ratio",)

    def equations(self, mode=None):
        ratio = self.var("ratio")
        return [
            self.var("flange_b.torque") * ratio + self.var("flange_a.torque"),
            self.var("flange_b.speed") - ratio * self.var("flange_a.speed"),
        ]

    def gear_ratios(self) -> tuple[float, ...]:
        return tuple(r * self.scale for r in self.parameters.ratios)

    def controls(self):
        return [Control("ratio", priority=0, required=True, choices=self.gear_ratios(), description="gear ratio")]

    def gear_transition(self, gear, dt_s, ratio):
        """Next gear index: the one whose ratio is chosen, if within the shift limit."""
        ratios = np.asarray(self.gear_ratios())
        chosen = np.argmin(np.abs(np.asarray(ratio, dtype=float)[..., None] - ratios), axis=-1).astype(float)
        allowed = np.abs(chosen - np.asarray(gear, dtype=float)) <= self.parameters.shift_limit
        return np.where(allowed, chosen, np.nan)

    def states(self):
        if self.parameters.shift_limit is None:
            return []
        n = len(self.parameters.ratios)
        return [
            State("gear", "-", 0, n - 1, None, None, ("ratio",), self.gear_transition,
                  f"gear index; at most {self.parameters.shift_limit} gear(s) per step",
                  choices=tuple(float(i) for i in range(n)))
        ]

    def mass_kg(self) -> float:
        return self.parameters.mass_kg  # constant mass at any ratio scale (Table 3.1)


@hookimpl
def ashev_component_types():
    return [Gearbox]
