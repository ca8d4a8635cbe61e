"""Packaged as ashev_std.topologies.spaces: design spaces for genome enumeration."""
