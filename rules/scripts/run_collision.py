"""Snakemake script of rule `collision`: run one collision and write its summary."""
import logging
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1]))  # noqa: F821

from postprocess.collision import run  # noqa: E402
from postprocess.config import Settings  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
w = snakemake.wildcards  # noqa: F821
col = Settings(snakemake.config).collision(w.law, w.kind, w.a, w.b, w.v)  # noqa: F821
logging.info("running %s", w)  # noqa: F821
summary = run(col, Path(snakemake.output.summary).parent)  # noqa: F821
logging.info("contact time %s s, restitution %s, energy closure %s, engine failure: %s",
             summary["contact_time_s"], summary["restitution"], summary["energy"]["closure_rel"],
             summary.get("engine_failure", "none"))
