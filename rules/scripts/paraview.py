"""Snakemake script of rule `paraview`: a picture sequence as a ParaView time series."""

import logging
from pathlib import Path

from postprocess.paraview import sequence_series

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
pvd = sequence_series(Path(snakemake.input[0]), Path(snakemake.output[0]))  # noqa: F821
logging.info("wrote %s", pvd)
