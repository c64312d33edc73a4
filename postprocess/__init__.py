"""Postprocessing and run preparation for the bed-impact DEM workflow.

Modules, one concept each:

- :mod:`postprocess.materials` -- materials, contact pairs and their checks
- :mod:`postprocess.config`    -- loading and validating config/config.yaml
- :mod:`postprocess.theory`    -- Hertz theory and the thesis contact law (eqs 4.4-4.20)
- :mod:`postprocess.twobody`   -- the two-body collision model (thesis 2.1, Appendix A)
- :mod:`postprocess.dump`      -- reader of LIGGGHTS text dumps
- :mod:`postprocess.engine`    -- writing deck includes and running LIGGGHTS
- :mod:`postprocess.collision` -- single-collision runs and their JSON summaries
- :mod:`postprocess.provenance`-- hashes of engine, law and deck
- :mod:`postprocess.figures`   -- the figures
"""
