"""Snakemake script of rule `settle_bed`: settle one bed for one law."""
import logging
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1]))  # noqa: F821

from postprocess.config import Settings  # noqa: E402
from postprocess.impact import settle  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
w = snakemake.wildcards  # noqa: F821
res = snakemake.resources  # noqa: F821
s = settle(Settings(snakemake.config).settling(w.law, w.bed), Path(snakemake.output.summary).parent,  # noqa: F821
           ranks=int(res.tasks), launcher=res.mpi)
logging.info("%s: kinetic energy %s J, max overlap %s m, %s yielded contacts, valid: %s", w,
             s["kinetic_energy_J"], s["max_overlap_m"], s["yielded_contacts"], s["valid"])
