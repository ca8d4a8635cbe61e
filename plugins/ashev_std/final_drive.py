"""Final drive and vehicle body: the demand of the drive cycle on the powertrain.

Longitudinal dynamics (thesis eqs. 3.1-3.5) give the wheel torque and speed per step; the
final drive (eq. 3.6, ratio ``i0``, 3 % loss) turns them into the torque and speed of its
shaft. Both are exogenous: they are the drivers the drive cycle fixes.

Sign: the shaft torque is the torque the final drive delivers to its node, so it is negative
while the vehicle is propelled and positive while it brakes. The loss always costs energy: in
traction the powertrain supplies ``P_wheel / eta``, in braking it receives ``P_wheel * eta``.
The glider (everything but the powertrain components) is carried by this instance's mass.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ashev import Component, ComponentParameters, Port, hookimpl

GRAVITY_M_S2 = 9.81


class FinalDriveParameters(ComponentParameters):
    ratio: float = Field(gt=0, description="final-drive ratio i0")
    efficiency: float = Field(0.97, gt=0, le=1)
    glider_mass_kg: float = Field(ge=0, description="vehicle mass without the powertrain components")
    frontal_area_m2: float = Field(gt=0)
    drag_coefficient: float = Field(ge=0)
    rolling_coefficient: float = Field(ge=0)
    wheel_radius_m: float = Field(gt=0)
    air_density_kg_m3: float = Field(1.2, gt=0)
    rotational_inertia_factor: float = Field(0.0, ge=0, description="lambda of eq. 3.5")


class FinalDrive(Component):
    type_name = "final_drive"
    description = "Vehicle body and final drive; the drive cycle's demand as exogenous input"
    Parameters = FinalDriveParameters
    ports = (Port("shaft", "rotational", "final-drive input shaft"),)

    def exogenous(self):
        return ("shaft.torque", "shaft.speed")

    def wheel_demand(self, cycle, total_mass_kg: float) -> tuple[np.ndarray, np.ndarray]:
        """Wheel torque [N*m] and speed [rad/s] per step: means over each step."""
        p = self.parameters
        v = np.asarray(cycle.speed_m_per_s, dtype=float)
        dt = float(cycle.dt_s)
        v_mean = 0.5 * (v[1:] + v[:-1])
        accel = np.diff(v) / dt
        alpha = np.arctan(np.asarray(cycle.grade, dtype=float)[:-1])
        moving = (v[1:] > 0) | (v[:-1] > 0)
        m = total_mass_kg
        force = (
            m * (1 + p.rotational_inertia_factor) * accel
            + 0.5 * p.air_density_kg_m3 * p.frontal_area_m2 * p.drag_coefficient * v_mean**2
            + np.where(moving, p.rolling_coefficient * m * GRAVITY_M_S2 * np.cos(alpha), 0.0)
            + np.where(moving, m * GRAVITY_M_S2 * np.sin(alpha), 0.0)
        )
        return force * p.wheel_radius_m, v_mean / p.wheel_radius_m

    def compute_exogenous(self, cycle, total_mass_kg):
        p = self.parameters
        wheel_torque, wheel_speed = self.wheel_demand(cycle, total_mass_kg)
        loss = np.where(wheel_torque > 0, 1.0 / p.efficiency, p.efficiency)
        return {
            "shaft.torque": -wheel_torque * loss / p.ratio,
            "shaft.speed": wheel_speed * p.ratio,
        }

    def mass_kg(self) -> float:
        return self.parameters.glider_mass_kg


@hookimpl
def ashev_component_types():
    return [FinalDrive]
