"""Snakemake script of the bed figure rules: one function of postprocess.bed_figures per rule."""

import logging
from pathlib import Path

from liggghts_inputs.config import Settings
from postprocess import bed_figures as bf
from postprocess import steel_bed as sbf

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
sm = snakemake  # noqa: F821
settings = Settings(sm.config)
inputs = [Path(p) for p in sm.input]
if sm.rule in ("fig4_9", "fig4_10"):
    bf.velocity_ratio_figure(settings, inputs, Path(sm.output.png), Path(sm.output.csv))
elif sm.rule == "ratio_table":
    bf.ratio_table(settings, inputs, Path(sm.output.csv))
elif sm.rule == "positions":
    bf.positions_figure(settings, inputs[0], Path(sm.output.png), Path(sm.output.gif))
elif sm.rule == "fig4_8":
    bf.vectors_figure(settings, inputs[0], Path(sm.output.png), Path(sm.output.csv))
elif sm.rule == "fig4_12":
    bf.regions_figure(settings, inputs, Path(sm.output.png), Path(sm.output.csv))
elif sm.rule == "bed3d":
    bf.bed3d_figure(settings, inputs[0], Path(sm.output.png))
elif sm.rule == "fig4_11":
    sbf.steel_bed_outputs(settings, dict(sm.input), Path(sm.output.png), Path(sm.output.csv), Path(sm.output.table))
elif sm.rule == "fig3_18d":
    sbf.bare_bottom_figure(settings, inputs, Path(sm.output.png), Path(sm.output.csv))
elif sm.rule == "compliant_bottom":
    sbf.compliant_bottom_figure(settings, dict(sm.input), Path(sm.output.png), Path(sm.output.csv))
logging.info("rule %s wrote %s", sm.rule, ", ".join(sm.output))
