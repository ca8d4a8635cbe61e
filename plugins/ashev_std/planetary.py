"""Planetary gear set (powersplit device), thesis eq. 3.13, lossless.

With ``R = ring teeth / sun teeth`` (78/30 for the Prius; the thesis text's "sun/ring" is a
slip, its eq. 4.27 needs ring/sun):

    tau_ring - R tau_sun = 0
    tau_carrier + tau_sun + tau_ring = 0
    omega_carrier (1 + R) - omega_sun - R omega_ring = 0

so the three port powers sum to zero. The ratio is structural (exact), not scaled (Table 3.1).
"""

from __future__ import annotations

from pydantic import Field

from ashev import Component, ComponentParameters, Port, hookimpl


class PlanetaryParameters(ComponentParameters):
    ring_teeth: int = Field(gt=0)
    sun_teeth: int = Field(gt=0)
    mass_kg: float = Field(ge=0)


class PlanetaryGearSet(Component):
    type_name = "planetary_gear_set"
    description = "Planetary gear set, lossless (thesis eq. 3.13); ratio = ring/sun teeth"
    Parameters = PlanetaryParameters
    ports = (
        Port("ring", "rotational", "ring gear"),
        Port("sun", "rotational", "sun gear"),
        Port("carrier", "rotational", "planet carrier"),
    )

    def equations(self, mode=None):
        ratio = self.param("ring_teeth") / self.param("sun_teeth")
        ring, sun, carrier = (self.var(f"{p}.torque") for p in ("ring", "sun", "carrier"))
        w_ring, w_sun, w_carrier = (self.var(f"{p}.speed") for p in ("ring", "sun", "carrier"))
        return [
            ring - ratio * sun,
            carrier + sun + ring,
            w_carrier * (1 + ratio) - w_sun - ratio * w_ring,
        ]

    def mass_kg(self) -> float:
        return self.parameters.mass_kg  # not scaled (Table 3.1)


@hookimpl
def ashev_component_types():
    return [PlanetaryGearSet]
