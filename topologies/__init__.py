"""Packaged as ashev_std.topologies: example topologies."""
