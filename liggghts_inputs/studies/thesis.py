"""The thesis's own study (`make figures`, rule ``all``): its targets, and the runs each figure reads.

Its plans are :class:`liggghts_inputs.config.Settings` (a target path's collision, settling,
impact or picture sequence, checked); this module says which runs each figure and table needs and
what the study makes (:func:`targets`). Every function takes the checked settings; the rules'
input functions (rules/common.smk) call them.
"""

from __future__ import annotations

from pathlib import Path

from liggghts_inputs.config import (
    Settings,
    check_target_number,
    collision_path,
    impact_path,
    sequence_path,
)
from liggghts_inputs.studies import friction


# --- the nylon beds (thesis 4.2.2) -------------------------------------------------------------
def impacts(settings: Settings, layers_list, cases=None, speeds=None) -> list[str]:
    """The impacts of the beds of these heights (cases and speeds as configured unless given)."""
    cfg = settings.cfg
    imp, inc = cfg["impacts"], cfg["beds"]["incident"]
    return [
        impact_path(law, settings.bed_label(n), inc, c, v)
        for law in cfg["beds"]["laws"]
        for n in layers_list
        for c in (cases or imp["cases"])
        for v in (speeds or imp["speeds"])
    ]


def fig4_9(settings: Settings) -> list[str]:
    """Fig 4.9: the 9-layer bed's velocity ratios."""
    return impacts(settings, [9])


def fig4_10(settings: Settings) -> list[str]:
    """Fig 4.10: the other heights' velocity ratios."""
    return impacts(settings, [n for n in settings.cfg["beds"]["layers"] if n != 9])


def ratio_table(settings: Settings) -> list[str]:
    """The table of every ratio beside the thesis's."""
    return impacts(settings, settings.cfg["beds"]["layers"])


def positions(settings: Settings, case) -> str:
    """Figs 4.7 and G.1: the bed every 8 ms after an impact of ``case``."""
    cfg = settings.cfg
    f = cfg["figures"]["positions"]
    case = int(check_target_number("case", case, "figure bed_positions"))
    return sequence_path(
        cfg["beds"]["laws"][0], settings.bed_label(f["layers"]), cfg["beds"]["incident"], case, f["v"], "positions"
    )


def vectors(settings: Settings) -> str:
    """Fig 4.8: the velocity vectors."""
    cfg = settings.cfg
    f = cfg["figures"]["vectors"]
    law = cfg["beds"]["laws"][0]
    return sequence_path(law, settings.bed_label(f["layers"]), cfg["beds"]["incident"], f["case"], f["v"], "vectors")


def regions(settings: Settings) -> list[str]:
    """Fig 4.12 and the region counts: the beds 8 ms after impact."""
    cfg = settings.cfg
    f = cfg["figures"]["regions"]
    law = cfg["beds"]["laws"][0]
    runs = [(9, v) for v in f["speeds_9_layers"]] + [(n, f["layers_at"]["v"]) for n in f["layers_at"]["layers"]]
    return [sequence_path(law, settings.bed_label(n), cfg["beds"]["incident"], f["case"], v, "at8ms") for n, v in runs]


def bed3d(settings: Settings) -> str:
    """The 3D bed cut open."""
    f = settings.cfg["figures"]["bed3d"]
    return sequence_path(f["law"], f["bed"], f["incident"], f["case"], f["v"], f["sequence"])


# --- the steel bed and the bottoms (thesis 3.2.3, 4.2.3) ---------------------------------------
def steel_bed(settings: Settings) -> dict[str, str]:
    """Fig 4.11: each law's impact on the steel bed and its every-step sequence."""
    sb = settings.cfg["steel_bed"]
    return {
        f"{law}_{kind}": (
            impact_path(law, sb["bed"], sb["incident"], 1, sb["v"])
            if kind == "impact"
            else sequence_path(law, sb["bed"], sb["incident"], 1, sb["v"], "history")
        )
        for law in sb["laws"]
        for kind in ("impact", "history")
    }


def bare_bottom(settings: Settings) -> list[str]:
    """Fig 3.18d: the incident on the bare bottom."""
    cfg = settings.cfg
    b = cfg["bottom"]["bare"]
    return [
        collision_path(law, "sphere-wall", f"{b['incident']}-{b['wall']}", v)
        for law in cfg["laws"]
        for v in b["speeds"]
    ]


def compliant_bottom(settings: Settings) -> dict[str, str]:
    """Fig 3.20: the bed on each compliant bottom, its impact and its sequence."""
    cfg = settings.cfg
    c, inc = cfg["bottom"]["compliant"], cfg["beds"]["incident"]
    law = cfg["beds"]["laws"][0]
    out = {}
    for name in c["bottoms"]:
        label = settings.bed_label(c["layers"], bottom=name)
        out[f"impact_{name}"] = impact_path(law, label, inc, c["case"], c["v"])
        out[f"sequence_{name}"] = sequence_path(law, label, inc, c["case"], c["v"], "bottom")
    return out


# --- single collisions (thesis 4.2.1) ----------------------------------------------------------
def collisions(settings: Settings, pairs, speeds, kind: str = "sphere-sphere") -> list[str]:
    """The collisions of these pairs and speeds under every configured law."""
    return [collision_path(law, kind, p, v) for law in settings.cfg["laws"] for p in pairs for v in speeds]


def fig4_1(settings: Settings) -> list[str]:
    """Fig 4.1: contact time against speed."""
    c = settings.cfg["collisions"]
    return collisions(settings, c["contact_time_pairs"], c["speeds"])


def restitution(settings: Settings) -> list[str]:
    """The restitution against speed."""
    c = settings.cfg["collisions"]
    return collisions(settings, c["restitution_pairs"], c["restitution_speeds"])


def energy(settings: Settings) -> list[str]:
    """Figs 4.4 and 4.5: the thesis law's force-overlap loop and energies."""
    c = settings.cfg["collisions"]
    return [collision_path("gaebler", "sphere-sphere", c["energy_pair"], v) for v in c["energy_speeds"]]


# --- the laws side by side ---------------------------------------------------------------------
def laws_restitution(settings: Settings) -> list[str]:
    """Every law's restitution of the comparison's pairs."""
    c = settings.cfg["comparison"]
    out = []
    for label in c["restitution_pairs"]:
        kind = "sphere-wall" if settings.is_wall_pair(label) else "sphere-sphere"
        out += [collision_path(law, kind, label, v) for law in c["laws"] for v in c["restitution_speeds"]]
    return out


def laws_bed(settings: Settings) -> list[str]:
    """Every law's impacts on the nylon beds."""
    cfg = settings.cfg
    c, imp, inc = cfg["comparison"], cfg["impacts"], cfg["beds"]["incident"]
    speeds = sorted(set(imp["speeds"]) | set(c["extra_bed_speeds"]))
    return [
        impact_path(law, settings.bed_label(n), inc, case, v)
        for law in c["laws"]
        for n in cfg["beds"]["layers"]
        for case in imp["cases"]
        for v in speeds
    ]


def laws_snapshot(settings: Settings) -> dict[str, str]:
    """Every law's bed 8 ms after the impact."""
    cfg = settings.cfg
    c, inc = cfg["comparison"], cfg["beds"]["incident"]
    snap = c["snapshot"]
    return {
        law: sequence_path(law, settings.bed_label(snap["layers"]), inc, snap["case"], snap["v"], "at8ms")
        for law in c["laws"]
    }


# --- what the study makes ----------------------------------------------------------------------
def paraview(settings: Settings) -> list[str]:
    """Every picture sequence the figures use (not `history`, which dumps every step for Fig 4.11's
    force curves) as a ParaView time series: results/paraview/.../{seq}/series.pvd."""
    seqs = [positions(settings, c) for c in settings.cfg["figures"]["positions"]["cases"]]
    seqs += [vectors(settings)] + regions(settings) + list(laws_snapshot(settings).values())
    seqs += [p for k, p in compliant_bottom(settings).items() if k.startswith("sequence_")]
    seqs += [bed3d(settings)]
    return sorted({str(Path(p).parent).replace("results/sequences/", "results/paraview/", 1) for p in seqs})


#: the single collisions' and the beds' figures
FIGURES = [
    "fig4_1_contact_time",
    "fig4_4_force_overlap",
    "fig4_5_energies",
    "restitution_vs_speed",
    "fig4_9_velocity_ratio_9_layers",
    "fig4_10_velocity_ratio_7_5_layers",
    "fig4_8_velocity_vectors",
    "fig4_12_regions",
]
#: the steel bed, the bottoms, the oblique collisions, the 3D bed
PRODUCTS = [
    "results/tables/velocity_ratio_vs_thesis.csv",
    "results/tables/regions.csv",
    "results/figures/fig4_11_steel_bed.png",
    "results/tables/steel_bed.csv",
    "results/figures/fig3_18d_bare_bottom.png",
    "results/figures/compliant_bottom.png",
    "results/tables/oblique.csv",
    "results/figures/oblique.png",
    "results/figures/bed3d.png",
]
#: the laws side by side
LAW_COMPARISON = [
    "results/figures/laws_restitution.png",
    "results/figures/laws_velocity_ratio.png",
    "results/figures/laws_steel_bed.png",
    "results/figures/laws_bed_8ms.png",
    "results/tables/law_comparison.csv",
]


def targets(settings: Settings) -> list[str]:
    """Every figure and table of the thesis's own study (`make figures`, rule all): single and
    oblique collisions, the nylon and steel beds, the bottoms, the friction study, the 3D bed, the
    laws side by side, and the ParaView series of every picture sequence."""
    cases = settings.cfg["figures"]["positions"]["cases"]
    return (
        [f"results/figures/{n}.png" for n in FIGURES]
        + [f"results/figures/bed_positions_case{c}.{ext}" for c in cases for ext in ("png", "gif")]
        + PRODUCTS
        + friction.targets()
        + paraview(settings)
        + LAW_COMPARISON
    )
