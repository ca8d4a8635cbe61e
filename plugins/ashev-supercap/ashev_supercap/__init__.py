"""ashev-supercap: a supercapacitor on the electrical bus, as a separately installed ashev plugin.

Registered through the ``ashev`` entry-point group (``supercap = "ashev_supercap"``); it brings
the component type, a catalogue entry and an example topology, and needs no change to ashev.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from ashev import hookimpl

from .supercap import Supercapacitor, SupercapacitorParameters

__all__ = ["Supercapacitor", "SupercapacitorParameters"]


def _folder(package: str) -> Path:
    return Path(str(resources.files(package)))


@hookimpl
def ashev_component_types():
    return [Supercapacitor]


@hookimpl
def ashev_catalogue_dirs():
    return [_folder("ashev_supercap.catalogue")]


@hookimpl
def ashev_topology_dirs():
    return [_folder("ashev_supercap.topologies")]
