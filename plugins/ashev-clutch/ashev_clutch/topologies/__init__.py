"""Packaged example topologies of ashev-clutch."""
