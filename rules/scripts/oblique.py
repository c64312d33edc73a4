"""Snakemake script of rule `oblique_figure`: the oblique collisions against theory (postprocess/oblique.py)."""

import logging
from pathlib import Path

from postprocess import oblique

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
sm = snakemake  # noqa: F821
df = oblique.outputs([Path(p) for p in sm.input], Path(sm.output.csv), Path(sm.output.png))
logging.info(
    "largest |e_t - theory| %.4g, largest |beta - theory| %.3g deg",
    (df.tangential_restitution - df.theory_e_t).abs().max(),
    (df.rebound_angle_deg - df.theory_beta_deg).abs().max(),
)
logging.info("rule %s wrote %s", sm.rule, ", ".join(sm.output))
