"""Snakemake script of rules `impact` and `sequence`: one impact on a settled bed."""
import logging
import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1]))  # noqa: F821

from postprocess.config import Settings  # noqa: E402
from postprocess.impact import impact  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
w = snakemake.wildcards  # noqa: F821
imp = Settings(snakemake.config).impact(w.law, w.bed, w.incident, w.case, w.v,  # noqa: F821
                                        sequence=getattr(w, "seq", None))
restart = Path(snakemake.input.bed).parent / "bed.restart"  # noqa: F821
res = snakemake.resources  # noqa: F821
s = impact(imp, restart, Path(snakemake.output.summary).parent,  # noqa: F821
           ranks=int(res.tasks), launcher=res.mpi)
logging.info("%s: velocity ratio %s, %s contacts, run %s s, engine failure: %s", w, s["velocity_ratio"],
             s["n_contacts"], s["t_end_s"], s.get("engine_failure", "none"))
