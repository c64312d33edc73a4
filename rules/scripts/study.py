"""Snakemake script of rule `study_friction`: the study's table and figure (postprocess/studies.py)."""

import logging
from pathlib import Path

from postprocess import studies

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
sm = snakemake  # noqa: F821
studies.friction_outputs([Path(p) for p in sm.input], Path(sm.output.csv), Path(sm.output.png))
logging.info("rule %s wrote %s", sm.rule, ", ".join(sm.output))
