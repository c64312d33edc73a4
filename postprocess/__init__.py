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
- :mod:`postprocess.figures`   -- the single-collision figures
- :mod:`postprocess.bed`       -- orthorhombic and rectangular beds, impact positions
- :mod:`postprocess.impact`    -- settling a bed and impacts on it
- :mod:`postprocess.render`    -- PyVista scenes of a bed, off screen
- :mod:`postprocess.bed_figures` -- the nylon-bed figures and tables
- :mod:`postprocess.steel_bed` -- the steel bed (Fig 4.11) and the bottom studies
- :mod:`postprocess.comparison`-- the contact laws side by side
- :mod:`postprocess.thesis`    -- the thesis's numbers drawn beside the project's
- :mod:`postprocess.studies`   -- small studies (friction and adhesion sensitivity)
"""
