"""The simulation side of the bed-impact DEM workflow: LIGGGHTS decks and the code that runs them.

The decks (``in.*``) and their include folders (``laws/``, ``materials/``, ``beds/``: the
includes a deck run by hand takes by default) are LIGGGHTS input; the Python packages turn the
config into runs and launch the engine. A simulation job writes a run directory (dumps, log,
``run.json``); reading it is :mod:`postprocess`'s work. The packages are layers, each importing
only from those before it (tests/test_layout.py holds it):

- :mod:`liggghts_inputs.physics` -- materials, contact theory and the law registry
- :mod:`liggghts_inputs.beds`    -- the beds: lattices, pours, deposits, their containers, their surface
- :mod:`liggghts_inputs.engine`  -- the engine: deck includes, launching LIGGGHTS, scratch, provenance
- :mod:`liggghts_inputs.runs`    -- the runs: a collision, a settling and an impact, a single contact
- :mod:`liggghts_inputs.config`  -- the config checked and turned into the thesis's run plans
- :mod:`liggghts_inputs.studies` -- the studies beyond it: the gap ledger, the fouling study, friction
"""
