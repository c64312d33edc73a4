"""Snakemake script of the study rules (postprocess/studies.py)."""
import logging
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1]))  # noqa: F821

from postprocess import studies  # noqa: E402
from postprocess.config import Settings  # noqa: E402
from postprocess.impact import impact  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
sm = snakemake  # noqa: F821
settings = Settings(sm.config)
if sm.rule == "study_friction_impact":
    w = sm.wildcards
    imp = studies.variant_impact(settings, w.bed, w.variant, w.spin, w.case, w.v)
    s = impact(imp, Path(sm.input.bed).parent / "bed.restart", Path(sm.output.summary).parent,
               ranks=int(sm.resources.tasks), launcher=sm.resources.mpi)
    logging.info("%s: velocity ratio %s", dict(w), s["velocity_ratio"])
else:
    studies.friction_outputs(settings, [Path(p) for p in sm.input], Path(sm.output.csv), Path(sm.output.png))
    logging.info("rule %s wrote %s", sm.rule, ", ".join(sm.output))
