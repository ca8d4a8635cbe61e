"""Internal combustion engine (thesis section 3.1.3) on a measured fuel map.

One rotational port. Its torque and speed are the preferred control candidates after a gear
(the thesis's driver list, eq. 4.23). The fuel rate is an explicit output: bilinear
interpolation of the fuel map (compiled, as scipy's), scaled so that BSFC is unchanged at
corresponding points (``mdot'(tau, omega) = S * mdot(tau / S, omega)``). No fuel is burnt at
zero torque (thesis). Full-load torque is the cubic fit of eq. 3.8, times ``S``.

As an engine runs in a car (``closed_throttle_drag: true``) it has two modes: ``fuelled``
(torque >= 0; fuelled idle costs fuel at zero torque) and ``unfuelled`` (torque = the
closed-throttle drag, -40 N*m in the source map, times ``S``; no fuel). With
``closed_throttle_drag: false`` (the thesis) it burns nothing at zero torque.

Whether it is fuelled is its output ``on``. With ``start_fuel_g > 0`` that is also a discrete
state of the dynamic programme, off at the start, and every step that turns it on burns
``start_fuel_g * S`` of fuel more (a larger engine takes more to start). The thesis's free
starts are ``start_fuel_g: 0``, which removes the state.

To stand for another engine of known peak brake thermal efficiency (Toyota's 40 % for the
2ZR-FXE), ``peak_efficiency`` divides the whole map's fuel, fuelled idle included, by one factor
so that the map's best point has that efficiency; its shape (where the engine is efficient,
relative to its best) is kept. Scaling by ``S`` leaves efficiency unchanged at corresponding
points, so the two compose.

The map's shape itself has one parameter, ``zero_load_fuel_factor``. Each speed's fuel is a
line in torque (a Willans line); its value at zero torque is the fuel that only overcomes
friction and pumping. The factor multiplies that intercept at every speed, fuelled idle
included, before ``peak_efficiency`` sets the level. Below 1 it stands for an engine with less
friction and pumping than the 1998 source (a broader island of good efficiency at part load);
1 keeps the source's shape. It is not a rating: where it differs from 1, it is a calibration
fitted to measured fuel on a declared training subset (``ashev validate --fit``).
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
from pydantic import ConfigDict, Field, model_validator

from ashev import (INFO, INPUT, OUTPUT, Component, ComponentParameters, Control, Cost, EnergyTerm, InputModel, Limit, Output,
                   Port, State, hookimpl)

from . import engine_kernels
from .machine_kernels import flat
from .tables import RPM, Curve, check_grid, fit_quality


class FuelMap(InputModel):
    model_config = ConfigDict(frozen=True)

    speeds_rpm: tuple[float, ...]
    torques_nm: tuple[float, ...]
    fuel_g_per_s: tuple[tuple[float, ...], ...]

    @model_validator(mode="after")
    def _shape(self):
        check_grid(self.speeds_rpm, self.torques_nm, self.fuel_g_per_s, "fuel_map")
        negative = [v for row in self.fuel_g_per_s for v in row if v < 0]
        if negative:
            raise ValueError(f"fuel_map: fuel rates are never negative; found {negative[0]:g} g/s")
        if not any(v > 0 for row in self.fuel_g_per_s for v in row):
            raise ValueError("fuel_map: an engine burns fuel somewhere on its map (every rate is 0)")
        return self


class EngineParameters(ComponentParameters):
    fuel_map: FuelMap
    full_load: Curve
    closed_throttle_torque_nm: float = Field(le=0)
    speed_factor: float = Field(1.0, ge=0.01, le=100, description="map speed axis scaling (ADVISOR style)")
    torque_factor: float = Field(1.0, ge=0.01, le=100, description="map torque axis scaling (ADVISOR style)")
    lhv_kj_per_g: float = Field(gt=0)
    fuel_density_g_per_l: float = Field(gt=0)
    mass_kg: float = Field(ge=0)
    closed_throttle_drag: bool = False
    start_fuel_g: float = Field(0.0, ge=0, description="fuel per engine start at scale 1; 0: free starts")
    zero_load_fuel_factor: float = Field(1.0, gt=0, le=2,
                                         description="multiplies the fuel at zero torque (friction, pumping) of each speed")
    peak_efficiency: float | None = Field(None, gt=0, lt=0.6,
                                          description="scale the map's fuel so its best brake thermal efficiency is this")
    torque_points: int = Field(21, ge=2, le=1001)
    speed_points: int = Field(21, ge=2, le=1001)


class EngineMap:
    """The scaled map of one catalogue entry (shared by its instances)."""

    def __init__(self, p: EngineParameters):
        speeds = np.asarray(p.fuel_map.speeds_rpm) * RPM * p.speed_factor
        torques = np.asarray(p.fuel_map.torques_nm) * p.torque_factor
        fuel = np.asarray(p.fuel_map.fuel_g_per_s) * p.speed_factor * p.torque_factor
        full_speeds = np.asarray(p.full_load.speeds_rpm) * RPM * p.speed_factor
        full_torques = np.asarray(p.full_load.torques_nm) * p.torque_factor
        self.cubic = np.polyfit(full_speeds, full_torques, 3)  # eq. 3.8, speed in rad/s
        self.full_load_fit = fit_quality(full_torques, np.polyval(self.cubic, full_speeds))
        self.min_speed = float(speeds[0])
        self.max_speed = float(speeds[-1])

        # Cells above full load are fill values: replace them by each speed's line of fuel
        # against torque through the valid cells (the map is linear in torque, Willans-like).
        limit = np.interp(speeds, full_speeds, full_torques)
        self.filled_cells = 0
        idle = np.empty(len(speeds))
        for row, speed_limit in enumerate(limit):
            valid = torques <= speed_limit + 1e-9
            slope, intercept = np.polyfit(torques[valid], fuel[row, valid], 1)
            self.filled_cells += int((~valid).sum())
            fuel[row, ~valid] = intercept + slope * torques[~valid]
            idle[row] = intercept
        # The map's shape: less (or more) friction and pumping fuel at every speed.
        fuel = fuel - (1.0 - p.zero_load_fuel_factor) * idle[:, None]
        idle = idle * p.zero_load_fuel_factor
        # Brake thermal efficiency at the map's measured points within full load; with
        # ``peak_efficiency`` the whole map's fuel is scaled by one factor so that its best point
        # has that efficiency: the map's shape is kept, its level is the stated engine's.
        inside = torques[None, :] <= limit[:, None] + 1e-9
        efficiency = torques[None, :] * speeds[:, None] / (fuel * p.lhv_kj_per_g * 1e3)
        self.map_peak_efficiency = float(np.max(np.where(inside, efficiency, 0.0)))
        self.efficiency_scale = 1.0
        if p.peak_efficiency is not None:
            self.efficiency_scale = p.peak_efficiency / self.map_peak_efficiency
            fuel = fuel / self.efficiency_scale
            idle = idle / self.efficiency_scale
        self.peak_efficiency = self.map_peak_efficiency * self.efficiency_scale
        zero_row = idle if p.closed_throttle_drag else np.zeros(len(speeds))
        grid_torques = np.concatenate([[0.0], torques])
        grid_fuel = np.column_stack([zero_row, fuel])
        self.max_map_torque = float(grid_torques[-1])
        # The bilinear map (engine_kernels.fuel_rate) on these axes: contiguous float arrays,
        # the kernel's one argument type.
        self.speeds = np.ascontiguousarray(speeds, dtype=float)
        self.torques = np.ascontiguousarray(grid_torques, dtype=float)
        self.fuel = np.ascontiguousarray(grid_fuel, dtype=float)

    def full_load(self, speed: np.ndarray) -> np.ndarray:
        speed = np.asarray(speed, dtype=float)
        inside = (speed >= self.min_speed - 1e-9) & (speed <= self.max_speed + 1e-9)
        return np.where(inside, np.maximum(np.polyval(self.cubic, speed), 0.0), 0.0)


_MAPS: dict[EngineParameters, EngineMap] = {}


class Engine(Component):
    type_name = "engine"
    description = "Internal combustion engine: fuel rate from an interpolated, scaled fuel map"
    Parameters = EngineParameters
    ports = (Port("shaft", "rotational", "crankshaft"),)
    mover = True

    def prepare(self) -> None:
        self.map  # the fits: a curve or map they cannot fit fails here, as the topology is read

    @cached_property
    def map(self) -> EngineMap:
        key = self.parameters
        if key not in _MAPS:
            _MAPS[key] = EngineMap(key)
        return _MAPS[key]

    @property
    def modes(self):
        return ("fuelled", "unfuelled") if self.parameters.closed_throttle_drag else ()

    def drag_torque(self) -> float:
        return self.parameters.closed_throttle_torque_nm * self.scale

    def equations(self, mode=None):
        if mode == "unfuelled":
            return [self.var("shaft.torque") - self.param("scale") * self.param("closed_throttle_torque_nm")]
        return []

    def fuelled(self, torque, speed):
        """Whether the engine burns fuel at this operating point (its ``on`` output)."""
        torque = np.asarray(torque, dtype=float)
        speed = np.asarray(speed, dtype=float)
        if self.parameters.closed_throttle_drag:
            return (torque >= 0) & (speed > 0)
        return (torque > 0) & (speed > 0)

    def fuel_rate(self, torque, speed):
        """Fuel mass flow [g/s]: ``S * mdot(torque / S, speed)``, zero unless fuelled; ``mdot``
        bilinear in the map (as scipy's ``RegularGridInterpolator``), its inputs held to the
        map's axes. Compiled (``engine_kernels``)."""
        shape = np.broadcast_shapes(np.shape(torque), np.shape(speed))
        out = np.empty(shape)
        m = self.map
        engine_kernels.fuel_rate(flat(torque, shape), flat(speed, shape), self.scale,
                                 self.parameters.closed_throttle_drag, m.speeds, m.torques, m.fuel, out.reshape(-1))
        return out

    def on(self, torque, speed):
        return self.fuelled(torque, speed).astype(float)

    def start_fuel_g(self) -> float:
        return self.parameters.start_fuel_g * self.scale

    def on_transition(self, state, dt_s, on):
        """The next on/off state is whether the chosen operating point is fuelled."""
        return np.broadcast_to(np.asarray(on, dtype=float), np.broadcast_shapes(np.shape(state), np.shape(on)))

    def start_cost(self, before, after):
        return np.where((np.asarray(before) < 0.5) & (np.asarray(after) >= 0.5), self.start_fuel_g(), 0.0)

    def states(self):
        if self.parameters.start_fuel_g <= 0:
            return []
        return [State("on", "-", 0, 1, 0.0, None, ("on",), self.on_transition,
                      f"engine fuelled (1) or off (0); a start burns {self.start_fuel_g():.3g} g",
                      choices=(0.0, 1.0), change_cost=self.start_cost, change_cost_adds_to="fuel")]

    def events(self, series):
        on = np.asarray(series[self.dotted("on")], dtype=float) >= 0.5
        before = np.concatenate([[False], on[:-1]])  # off before the first step
        return {"engine_starts": (on & ~before).astype(float)}

    def energy(self, series, dt_s, *, variant=None):
        fuel_g = np.asarray(series[self.dotted("fuel_rate")], dtype=float) * dt_s
        starts = self.events(series)["engine_starts"]
        lhv = self.parameters.lhv_kj_per_g * 1e3
        fuel_kwh = (float(np.sum(fuel_g)) + float(np.sum(starts)) * self.start_fuel_g()) * lhv / 3.6e6
        work = np.asarray(series[self.dotted("shaft.torque")]) * np.asarray(series[self.dotted("shaft.speed")])
        work_kwh = float(np.sum(work)) * dt_s / 3.6e6
        return [
            EnergyTerm("fuel energy", fuel_kwh, INPUT, "fuel burnt (starts included) times its lower heating value"),
            EnergyTerm(f"{self.name} shaft work", work_kwh, INFO, "net work at the crankshaft"),
            EnergyTerm(f"{self.name} losses", fuel_kwh - work_kwh, OUTPUT,
                       "fuel energy not turned into shaft work: heat, starts, and drag while motored"),
        ]

    def max_torque(self, speed):
        return self.scale * self.map.full_load(speed)

    def outputs(self):
        return [Output("fuel_rate", ("shaft.torque", "shaft.speed"), self.fuel_rate, "g/s", "fuel mass flow"),
                Output("on", ("shaft.torque", "shaft.speed"), self.on, "-", "1 while fuelled")]

    def controls(self):
        p = self.parameters
        top = float(np.max(self.map.full_load(self.map.speeds))) * self.scale
        return [
            Control("shaft.torque", priority=20, lower=0.0, upper=top, points=p.torque_points),
            Control("shaft.speed", priority=21, lower=0.0, upper=self.map.max_speed, points=p.speed_points),
        ]

    def limits(self):
        lowest = self.drag_torque() if self.parameters.closed_throttle_drag else 0.0
        tolerance = 1e-9 * max(1.0, abs(lowest))

        def torque(t, w):
            above = np.where(t > 0, self.max_torque(w) - t, 0.0)
            # Negative torque only as the exact closed-throttle drag.
            below = np.where(t < 0, -np.abs(t - lowest) + tolerance, 0.0)
            return np.minimum(above, below)

        drag = self.parameters.closed_throttle_drag

        def speed(t, w):
            fuelled = (t > 0) | ((t == 0) & (w > 0) & drag)
            running = np.where(fuelled, w - self.map.min_speed, w)  # fuelled needs the idle speed
            return np.minimum(running, self.map.max_speed - w)

        return [
            Limit("torque", ("shaft.torque", "shaft.speed"), torque, "full-load torque; drag only unfuelled"),
            Limit("speed", ("shaft.torque", "shaft.speed"), speed, "idle to maximum speed when running"),
        ]

    def costs(self):
        p = self.parameters
        return [
            Cost("fuel", "g", "fuel_rate", "fuel burnt", energy_j_per_unit=p.lhv_kj_per_g * 1e3,
                 litres_per_unit=1.0 / p.fuel_density_g_per_l)
        ]

    def mass_kg(self) -> float:
        return self.parameters.mass_kg * self.scale

    def fits(self):
        return {"full_load_torque": {**self.map.full_load_fit, "form": "cubic in speed [rad/s] (eq. 3.8)"}}

    def peak_efficiency(self) -> float:
        """Best brake thermal efficiency over the map's points (after ``peak_efficiency`` scaling)."""
        return self.map.peak_efficiency


@hookimpl
def ashev_component_types():
    return [Engine]


@hookimpl
def ashev_component_plots(component, series, directory, formats):
    """The fuel map as BSFC contours with the run's operating points, their area by the fuel
    burnt there (thesis Fig. 7.7)."""
    if not isinstance(component, Engine):
        return []
    from pathlib import Path

    from ashev.plots import pyplot, save_figure

    plt = pyplot()
    engine_map = component.map
    speeds = np.linspace(engine_map.min_speed, engine_map.max_speed, 120)
    full = component.max_torque(speeds)
    torques = np.linspace(1.0, float(full.max()), 120)
    w, t = np.meshgrid(speeds, torques)
    bsfc = component.fuel_rate(t, w) / (t * w / 3.6e6)
    bsfc[t > component.max_torque(w)] = np.nan
    fig, ax = plt.subplots(figsize=(8, 5))
    best = float(np.nanmin(bsfc))  # contours from just above the best point, over the usual range of a map
    levels = np.unique(np.round(np.linspace(best + 3.0, min(float(np.nanpercentile(bsfc, 90)), best + 180.0), 12)))
    contours = ax.contour(w * 60 / (2 * np.pi), t, bsfc, levels=levels, cmap="viridis")
    ax.clabel(contours, fmt="%d", fontsize=7)
    ax.plot(speeds * 60 / (2 * np.pi), full, "k-", label="full load")
    ax.plot([], [], color=plt.get_cmap("viridis")(0.5), label="BSFC contours [g/kWh]")
    torque = np.asarray(series[component.dotted("shaft.torque")], dtype=float)
    speed = np.asarray(series[component.dotted("shaft.speed")], dtype=float)
    on = torque > 0
    fuel = np.nan_to_num(np.asarray(component.fuel_rate(torque[on], speed[on]), dtype=float))
    area = 4.0 + 60.0 * fuel / max(float(fuel.max()), 1e-9) if fuel.size else 8.0
    ax.scatter(speed[on] * 60 / (2 * np.pi), torque[on], s=area, c="r", alpha=0.45, edgecolors="none",
               label=f"operating points ({int(on.sum())} fuelled steps; area by fuel rate)")
    ax.set_xlabel("speed [rpm]")
    ax.set_ylabel("torque [N*m]")
    ax.set_title(f"{component.name}: BSFC [g/kWh] and the run's operating points", fontsize=10)
    rpm = speeds * 60 / (2 * np.pi)
    margin = 0.03 * (rpm[-1] - rpm[0])
    ax.set_xlim(rpm[0] - margin, rpm[-1] + margin)  # the points at the map's ends are whole
    ax.set_ylim(0.0, 1.08 * float(full.max()))
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.12), fontsize="small", frameon=False, ncol=3)
    fig.tight_layout()
    return save_figure(fig, Path(directory) / f"{component.name}_map", formats)
