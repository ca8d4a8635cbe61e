"""Packaged as ashev_std.cycles: drive cycles."""
