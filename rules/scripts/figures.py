"""Snakemake script of the figure rules: one function of postprocess.figures per rule."""

import logging
from pathlib import Path

from liggghts_inputs.config import Settings
from postprocess import figures

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")  # noqa: F821
settings = Settings(snakemake.config)  # noqa: F821
make = {
    "fig4_1": figures.contact_time_figure,
    "fig4_4": figures.force_overlap_figure,
    "fig4_5": figures.energy_figure,
    "restitution": figures.restitution_figure,
}[snakemake.rule]  # noqa: F821
make(settings, [Path(p) for p in snakemake.input], Path(snakemake.output.png), Path(snakemake.output.csv))  # noqa: F821
logging.info("wrote %s and %s", snakemake.output.png, snakemake.output.csv)  # noqa: F821
