"""The engine: how a deck becomes a run of LIGGGHTS.

- :mod:`liggghts_inputs.engine.includes`   -- the deck includes of materials and contact pairs
- :mod:`liggghts_inputs.engine.launch`     -- launching LIGGGHTS (MPI, retries, whole runs only)
- :mod:`liggghts_inputs.engine.scratch`    -- a run's locked scratch directory, disk space, sweeping
- :mod:`liggghts_inputs.engine.provenance` -- hashes of the engine, the law and the deck
"""
