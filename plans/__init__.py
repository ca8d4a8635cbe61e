"""Packaged as ashev_std.plans: screening plans."""
