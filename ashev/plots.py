"""Plots of a run (thesis Fig. 7.6 style), and the plugins' component plots through a hook.

matplotlib is imported here only, with the non-interactive Agg backend.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def write_plots(result, directory: str | Path, plugin_manager=None) -> list[Path]:
    """Write the run's PNG plots into ``directory``; returns the files written."""
    plt = _pyplot()
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    series = result.series
    if not series:
        return []
    time_s = series["time_s"]
    model = result.model
    written = []

    states = [name for name in result.states if name in series]
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    ax = axes[0]
    ax.plot(time_s, series["speed_m_per_s"] * 3.6, color="0.4", label="speed")
    ax.set_ylabel("speed [km/h]")
    if states:
        twin = ax.twinx()
        for name in states:
            twin.plot(time_s, series[name], label=name)
        twin.set_ylabel("state")
        twin.legend(loc="upper right")
    ax.set_title(f"{result.topology} on {result.cycle}: {result.status}, score {result.score:.1f}")
    rates = [(c, cost) for c in model.topology.instances.values() for cost in c.costs()]
    for component, cost in rates:
        cumulative = np.cumsum(np.nan_to_num(series[component.dotted(cost.rate)]))
        axes[1].plot(time_s, cumulative, label=f"{component.dotted(cost.name)} [{cost.unit}]")
    axes[1].set_ylabel("cumulative cost")
    axes[1].legend(loc="upper left")
    for component in model.topology.instances.values():
        for port in component.ports:
            through, _ = component.port_variables(port.name)
            if port.domain == "rotational":
                axes[2].plot(time_s, series[component.dotted(through)], label=component.dotted(port.name), lw=0.8)
    axes[2].set_ylabel("torque [N*m]")
    axes[2].set_xlabel("time [s]")
    axes[2].legend(loc="upper right", fontsize="small", ncol=2)
    fig.tight_layout()
    path = directory / "trajectory.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)

    discrete = [n for n in model.controls if model.control_specs()[n].discrete and n in series]
    if discrete:
        fig, ax = plt.subplots(figsize=(9, 3))
        for name in discrete:
            ax.step(time_s, series[name], where="post", label=name)
        ax.set_xlabel("time [s]")
        ax.legend()
        fig.tight_layout()
        path = directory / "discrete_controls.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    if plugin_manager is None:
        from .plugins import get_plugin_manager

        plugin_manager = get_plugin_manager()
    for component in model.topology.instances.values():
        for files in plugin_manager.hook.ashev_component_plots(component=component, series=series, directory=directory):
            written.extend(Path(f) for f in files or ())
    return written
