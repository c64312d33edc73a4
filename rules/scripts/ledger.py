"""Snakemake script of rule `ledger`: the gap ledger's tables and figure (postprocess/ledger.py)."""

import logging
from pathlib import Path

from postprocess import ledger

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
sm = snakemake  # noqa: F821
table, versus = ledger.outputs(
    [Path(p) for p in sm.input],
    Path(sm.output.csv),
    Path(sm.output.versus),
    Path(sm.output.png),
    speeds=sm.config["ledger"]["speeds"],
)
for row in versus.itertuples():
    logging.info(
        "%s: largest deviation from the thesis's DEM %s, outside the experiment's bands by up to %s",
        row.entry,
        row.dem_max_abs_deviation,
        row.experiment_max_outside,
    )
logging.info("rule %s wrote %s", sm.rule, ", ".join(sm.output))
