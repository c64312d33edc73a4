"""The runs: one plan each, with its checks, its deck variables and how it is launched.

- :mod:`liggghts_inputs.runs.collision`      -- a single collision (two spheres, a sphere on a wall)
- :mod:`liggghts_inputs.runs.impact`         -- settling a bed, and an impact on it
- :mod:`liggghts_inputs.runs.single_contact` -- the single contact of the fouling study
"""
