"""The simulation side of the bed-impact DEM workflow: LIGGGHTS decks and the code that runs them.

The decks (``in.*``) and their includes (``laws/``, ``materials/``, ``beds/``) are LIGGGHTS
input; the Python modules turn the config into runs and launch the engine. A simulation job
writes a run directory (dumps, log, ``run.json``); reading it is :mod:`postprocess`'s work.

- :mod:`liggghts_inputs.config`    -- config/config.yaml checked and turned into run plans
- :mod:`liggghts_inputs.materials` -- materials, contact pairs and their checks
- :mod:`liggghts_inputs.theory`    -- Hertz theory and the thesis contact law (eqs 4.4-4.20): time steps
- :mod:`liggghts_inputs.bed`       -- orthorhombic and rectangular beds, impact positions, processor grids
- :mod:`liggghts_inputs.collision` -- the plan of a single collision, and running it
- :mod:`liggghts_inputs.impact`    -- the plans of settling a bed and of an impact on it, and running them
- :mod:`liggghts_inputs.studies`   -- the plans of the studies' runs
- :mod:`liggghts_inputs.engine`    -- writing deck includes and launching LIGGGHTS (MPI, retries, scratch)
- :mod:`liggghts_inputs.provenance`-- hashes of engine, law and deck
"""
