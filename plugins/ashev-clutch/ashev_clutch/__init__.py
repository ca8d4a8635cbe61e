"""ashev-clutch: a clutch between two shafts, as a separately installed ashev plugin.

Registered through the ``ashev`` entry-point group (``clutch = "ashev_clutch"``); it brings
the component type, a catalogue entry and an example topology, and needs no change to ashev.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from ashev import hookimpl

from .clutch import Clutch, ClutchParameters

__all__ = ["Clutch", "ClutchParameters"]


def _folder(package: str) -> Path:
    return Path(str(resources.files(package)))


@hookimpl
def ashev_component_types():
    return [Clutch]


@hookimpl
def ashev_catalogue_dirs():
    return [_folder("ashev_clutch.catalogue")]


@hookimpl
def ashev_topology_dirs():
    return [_folder("ashev_clutch.topologies")]
