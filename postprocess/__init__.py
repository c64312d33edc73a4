"""Postprocessing for the bed-impact DEM workflow: reading run directories, measuring, drawing.

This is the analysis side. How a run is planned and launched is :mod:`liggghts_inputs`; nothing
there imports from here.

Modules, one concept each:

- :mod:`postprocess.dump`        -- reader of LIGGGHTS text dumps (plain or gzipped)
- :mod:`postprocess.summary`     -- what every summary carries from its run record; writing it
- :mod:`postprocess.collision`   -- a single collision's summary: contact time, restitution, energies
- :mod:`postprocess.oblique`     -- oblique collisions: the rebound with friction, against rigid-body theory
- :mod:`postprocess.impact`      -- a settled bed's and an impact's summaries: velocity ratio, events
- :mod:`postprocess.twobody`     -- the two-body collision model (thesis 2.1, Appendix A)
- :mod:`postprocess.png`         -- every PNG written as small as it can be for the same picture
- :mod:`postprocess.figures`     -- the single-collision figures
- :mod:`postprocess.render`      -- PyVista scenes of a bed, off screen
- :mod:`postprocess.paraview`    -- picture sequences as ParaView time series
- :mod:`postprocess.bed_figures` -- the nylon-bed figures and tables
- :mod:`postprocess.steel_bed`   -- the steel bed (Fig 4.11) and the bottom studies
- :mod:`postprocess.comparison`  -- the contact laws side by side
- :mod:`postprocess.thesis`      -- the thesis's numbers drawn beside the project's
- :mod:`postprocess.studies`     -- the friction study's tables and figures
- :mod:`postprocess.ledger`      -- the gap ledger's table and figure
- :mod:`postprocess.fouling`     -- the fouling study: each impact classified, the regime maps
- :mod:`postprocess.fouling_edges`   -- the fouling study's thresholds located by bisection
- :mod:`postprocess.fouling_figures` -- the fouling study's figures
- :mod:`postprocess.kernel`      -- the deposition kernel: what stays per impact, its closed forms, over a flow
"""
