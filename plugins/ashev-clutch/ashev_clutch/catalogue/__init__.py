"""Packaged catalogue of ashev-clutch: one YAML file per entry."""
