"""Snakemake script of the law-comparison rules: one function of postprocess.comparison per rule."""

import logging
from pathlib import Path

from liggghts_inputs.config import Settings
from postprocess import comparison as cmp

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
sm = snakemake  # noqa: F821
settings = Settings(sm.config)
out = sm.output
if sm.rule == "laws_restitution":
    cmp.restitution_figure(settings, [Path(p) for p in sm.input], Path(out.png), Path(out.csv))
elif sm.rule == "laws_velocity_ratio":
    cmp.velocity_ratio_figure(settings, [Path(p) for p in sm.input], Path(out.png), Path(out.csv))
elif sm.rule == "laws_steel_bed":
    cmp.steel_bed_figure(settings, Path(sm.input[0]), Path(out.png))
elif sm.rule == "laws_snapshot":
    cmp.snapshot_figure(settings, {k: Path(v) for k, v in dict(sm.input).items()}, Path(out.png))
elif sm.rule == "law_comparison":
    cmp.comparison_table(
        settings, Path(sm.input.restitution), Path(sm.input.ratio), Path(sm.input.steel), Path(out.csv), Path(out.html)
    )
logging.info("rule %s wrote %s", sm.rule, ", ".join(out))
