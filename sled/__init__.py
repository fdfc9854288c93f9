"""Bobsleigh descent simulator: a MuJoCo sled on surveyed track, F.A.S.T. runner friction.

Subpackages of the project:

- :mod:`friction` -- F.A.S.T. ice friction and ice physics (no MuJoCo).
- :mod:`tracks` -- survey data, track geometry and meshes.
- :mod:`models` -- sled and runner models.
- :mod:`sled` -- simulation, CLI, radar analysis, recording.
"""

__version__ = "0.1.0"
