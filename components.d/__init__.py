"""Packaged as ashev_std.catalogue: the component catalogue, one YAML file per entry."""
