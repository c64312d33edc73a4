"""The mechanism study of the fouling study's powdery bed (`make mechanisms`, rule ``mechanisms``;
config ``fouling.mechanisms``; docs/fouling.md): why the bed never gives the incident back.

Its plans are the fouling study's (:class:`liggghts_inputs.studies.fouling.Study`): each entry is a
variant of ``fouling.variants``, mapped at the table's speeds (or, for the entries of ``maps``, at
every speed of the main map, its edges located), and the single contact of each batch
(:mod:`liggghts_inputs.runs.single_contact`). This module says which maps the study reads and what
it makes (:func:`targets`).
"""

from __future__ import annotations

from liggghts_inputs.studies.fouling import MAIN, Study, substudy_entries, substudy_labels, substudy_outcomes


def config(study: Study) -> dict:
    """The study's config section, ``fouling.mechanisms``."""
    return study.f["mechanisms"]


def entries(study: Study) -> list[str]:
    """The variants of the mechanism table (``main``: the configured study)."""
    return substudy_entries(study, "mechanisms")


def outcomes(study: Study) -> dict[str, str]:
    """Each entry's regime map (its every impact, classified)."""
    return substudy_outcomes(study, "mechanisms")


def speeds(study: Study) -> list[float]:
    """The table's speeds: as configured, or every speed its entries other than main map."""
    if config(study).get("speeds"):
        return sorted(float(v) for v in config(study)["speeds"])
    return sorted({v for e in entries(study) if e != MAIN for v in study.variant_study(e).speeds})


def labels(study: Study) -> dict[str, str]:
    """The entries' names in the table and the figure."""
    return substudy_labels(study, "mechanisms", "as configured")


def maps(study: Study) -> list[str]:
    """The entries mapped at every speed of the main map, the configured study first."""
    return [MAIN] + [v for v in config(study).get("maps", []) if v != MAIN]


def targets() -> list[str]:
    """What the study makes: the mechanism table and figure, the single contact's table and
    figure, and the mapped entries' maps and edges."""
    return [
        "results/tables/fouling_mechanisms.csv",
        "results/figures/fouling_mechanisms.png",
        "results/tables/fouling_single_contact.csv",
        "results/figures/fouling_single_contact.png",
        "results/tables/fouling_mechanism_edges.csv",
        "results/figures/fouling_mechanism_maps.png",
        "results/figures/fouling_mechanism_edges.png",
    ]
