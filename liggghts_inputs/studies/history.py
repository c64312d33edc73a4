"""The bed-history study (`make history`, rule ``history``; config ``fouling.history``;
docs/fouling.md, "Beds with a history"): fouling beds whose contacts have already yielded.

Every bed of the fouling study so far is fresh: poured under elastic Hertz and settled so that no
contact has yielded. A real fouling layer is loaded by what it has been through, and a contact that
has yielded reloads elastically up to its largest past force and holds its adhesion over the larger
unloading radius (eq 4.17). Each entry is a variant of ``fouling.variants`` whose bed has a history
(a ``press``: the settled bed pressed under a flat lid to a consolidation stress and released,
:meth:`liggghts_inputs.runs.impact.Settling.press_include`), with its hypothesis written in the
config before it ran; its plans are the fouling study's (:class:`liggghts_inputs.studies.fouling.Study`).
The study's calibration plane (``fouling.history.plane``) spans the two parameters a fouling layer's
DEM leaves open, the surface energy and the bed's consolidation stress, on a grid: each point and
batch a generated variant (:func:`plane_variants`) at the experiment's speeds of that batch.
This module says which entries and beds the study reads and what it makes (:func:`targets`).
"""

from __future__ import annotations

import dataclasses
import math

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.studies.fouling import (
    Study,
    bed_path,
    kernel_targets,
    substudy_entries,
    substudy_labels,
    substudy_outcomes,
)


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


def stress_tag(stress: float) -> str:
    """A consolidation stress [Pa] in a name: 300k, 1M, 2p5M (the plane's beds and variants; a
    decimal point as p, as the workflow's names allow)."""
    for unit, scale in (("M", 1e6), ("k", 1e3)):
        if stress >= scale:
            return f"{stress / scale:g}{unit}".replace(".", "p")
    return f"{stress:g}".replace(".", "p")


def plane_name(batch: str, gamma: float, stress: float) -> str:
    """The variant of the plane's point (surface energy factor ``gamma``, stress [Pa]) for ``batch``:
    plane_b2_g50_s1M is 50 % of the configured surface energy and 1 MPa (a decimal point as p)."""
    return f"plane_{batch}_g{100 * gamma:g}".replace(".", "p") + f"_s{stress_tag(stress)}"


def _plane_spec(cfg: dict, where: str) -> dict | None:
    plane = ((cfg["fouling"].get("history") or {}).get("plane")) or None
    if not plane:
        return None
    w = f"{where}.history.plane"
    for key in ("gamma", "stress"):
        values = plane[key]
        if not values or any(not (math.isfinite(x) and x > 0) for x in values) or len(set(values)) != len(values):
            raise InputError(f"{w}.{key} = {values}: distinct numbers > 0")
    if plane["calibrate"] not in plane["batches"]:
        raise InputError(f"{w}.calibrate = {plane['calibrate']!r}: not one of the plane's batches")
    for name, spec in plane["batches"].items():
        if name not in cfg["fouling"]["batches"]:
            raise InputError(f"{w}.batches.{name}: not in fouling.batches")
        if not spec["speeds"]:
            raise InputError(f"{w}.batches.{name}.speeds: at least one speed")
    return plane


def plane_variants(cfg: dict, where: str) -> dict[str, dict]:
    """The plane's points as ``fouling.variants`` entries: for each surface energy factor g (of
    every material the study names), consolidation stress and batch, the configured bed pressed to
    that stress (a bed of its own per stress, shared by the batches' variants) under the scaled
    surface energy, mapped at the batch's speeds with its ensemble."""
    plane = _plane_spec(cfg, where)
    if plane is None:
        return {}
    f = cfg["fouling"]
    names = [f["material"], f["bottom"]]
    bed = {k: v for k, v in f["beds"][f["bed"]].items() if k != "press"}
    out = {}
    for g in plane["gamma"]:
        materials = {m: {"gamma": g * cfg["materials"][m]["gamma"]} for m in names}
        for s in plane["stress"]:
            bed_name = f"p{stress_tag(s)}"
            for batch, spec in plane["batches"].items():
                out[plane_name(batch, g, s)] = {
                    "label": f"gamma x {g:g}, pressed to {s / 1e3:g} kPa",
                    "purpose": "calibration plane",
                    "hypothesis": plane["hypothesis"],
                    "set": {
                        "materials": materials,
                        "fouling": {
                            "beds": {bed_name: {**bed, "press": {"stress": float(s)}}},
                            "bed": bed_name,
                            "press": dict(plane["press"]),
                            "map_batches": [batch],
                            "speeds": [float(v) for v in spec["speeds"]],
                            "ensemble": int(spec["ensemble"]),
                        },
                    },
                }
    return out


def plane_points(study: Study) -> list[dict]:
    """The plane's variants: name, batch, surface energy factor and absolute value, stress."""
    plane = config(study).get("plane")
    if not plane:
        return []
    gamma0 = study.material.gamma
    return [
        {"variant": plane_name(b, g, s), "batch": b, "gamma_factor": g, "gamma": g * gamma0, "stress_Pa": s}
        for g in plane["gamma"]
        for s in plane["stress"]
        for b in plane["batches"]
    ]


def plane_outcomes(study: Study) -> dict[str, str]:
    """Each of the plane's variants' regime maps."""
    return {p["variant"]: f"results/fouling/{p['variant']}/outcomes.csv" for p in plane_points(study)}


def targets(study: Study) -> list[str]:
    """What the study makes: the outcome table and figure of its entries, the beds' history, and
    (if configured) the calibration plane's table and figure."""
    out = [
        "results/tables/fouling_history.csv",
        "results/figures/fouling_history.png",
        "results/tables/fouling_history_beds.csv",
        "results/figures/fouling_history_beds.png",
    ]
    if config(study).get("plane"):
        out += ["results/tables/fouling_plane.csv", "results/figures/fouling_plane.png"]
    if config(study).get("best"):
        out += kernel_targets(config(study)["best"])
    return out
