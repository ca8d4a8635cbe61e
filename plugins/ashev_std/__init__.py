"""The standard component library of ashev.

Each module is a plugin registered through the ``ashev`` entry-point group, exactly as a
third-party package would register its components.
"""
