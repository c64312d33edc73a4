"""The bed-history study (`make history`, rule ``history``; config ``fouling.history``;
docs/fouling.md, "Beds with a history"): fouling beds whose contacts have already yielded.

Every bed of the fouling study so far is fresh: poured under elastic Hertz and settled so that no
contact has yielded. A real fouling layer is loaded by what it has been through, and a contact that
has yielded reloads elastically up to its largest past force and holds its adhesion over the larger
unloading radius (eq 4.17). Each entry is a variant of ``fouling.variants`` whose bed has a history
(a ``press``: the settled bed pressed under a flat lid to a consolidation stress and released,
:meth:`liggghts_inputs.runs.impact.Settling.press_include`), with its hypothesis written in the
config before it ran; its plans are the fouling study's (:class:`liggghts_inputs.studies.fouling.Study`).
This module says which entries and beds the study reads and what it makes (:func:`targets`).
"""

from __future__ import annotations

import dataclasses
import math

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair
from liggghts_inputs.studies.fouling import Study, bed_path, substudy_entries, substudy_labels, substudy_outcomes


def config(study: Study) -> dict:
    """The study's config section, ``fouling.history``."""
    return study.f["history"]


def entries(study: Study) -> list[str]:
    """The variants of the study (``main``: the configured, fresh bed)."""
    return substudy_entries(study, "history")


def outcomes(study: Study) -> dict[str, str]:
    """Each entry's regime map (its every impact, classified)."""
    return substudy_outcomes(study, "history")


def beds(study: Study) -> dict[str, str]:
    """Each entry's settled (and pressed) bed summary."""
    return {v: bed_path(v, study.variant_study(v).f["bed"]) for v in entries(study)}


def speeds(study: Study) -> list[float]:
    """The table's speeds [m/s]."""
    return sorted(float(v) for v in config(study)["speeds"])


def labels(study: Study) -> dict[str, str]:
    """The entries' names in the tables and figures."""
    return substudy_labels(study, "history", "fresh (as configured)")


def stresses(study: Study) -> dict[str, float]:
    """Each entry's consolidation stress [Pa] (0: not pressed)."""
    out = {}
    for v in entries(study):
        s = study.variant_study(v)
        out[v] = float((s.f["beds"][s.f["bed"]].get("press") or {}).get("stress") or 0.0)
    return out


def yield_stress_estimate(study: Study, solid_fraction: float, coordination: float) -> float:
    """The consolidation stress [Pa] at which the mean contact of the bed yields: a contact of two
    mean bed particles yields at the repulsive force F_el (eq 4.20) and carries F_adh (its adhesion,
    eq 4.17 at R_c = R*) at rest, so a load of F_el - F_adh more yields it; under a stress sigma a
    contact of a packing of solid fraction phi and coordination number Z carries pi d^2 sigma /
    (phi Z) on average. (The strongest contacts of a random packing carry a few times the mean: they
    yield at a fraction of it.)"""
    m = dataclasses.replace(study.material, d=study.bed().d)
    pair = Pair(m, m)
    load = theory.elastic_limit_force(pair) - theory.adhesion_force(pair, pair.Rstar)
    return load * solid_fraction * coordination / (math.pi * m.d**2)


def targets() -> list[str]:
    """What the study makes: the outcome table and figure of its entries, and the beds' history."""
    return [
        "results/tables/fouling_history.csv",
        "results/figures/fouling_history.png",
        "results/tables/fouling_history_beds.csv",
        "results/figures/fouling_history_beds.png",
    ]
