"""Studies outside the thesis's own runs, as Snakemake targets on the pipeline's settled beds.

`friction` (rule ``study_friction``, config ``studies.friction``): the velocity ratio of impacts on
the pipeline's own settled thesis-law beds (results/beds/gaebler/<bed>/) with the configured
materials, with friction off (mu = 0), adhesion off (gamma = 0) and both off, each with spin off
(the thesis) and on. Only the impact uses the changed materials; the bed is the one every other
figure uses, settled once with the configured ones. Writes results/studies/friction_adhesion.csv
and results/figures/study_friction_adhesion.png:

    .venv/bin/snakemake --cores 2 results/studies/friction_adhesion.csv

It shows which parts of the contact law the bed's velocity ratio is sensitive to (docs/findings.md).
This module plans the study's runs; its table and figure are :mod:`postprocess.studies`.
"""

from __future__ import annotations

import dataclasses

from liggghts_inputs.config import Settings, check_target_number, speed_token
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.impact import Impact

#: variant token (in the target path) -> (label, change of every material's properties)
VARIANTS = {
    "configured": ("as configured", {}),
    "mu0": ("mu = 0", {"mu": 0.0}),
    "gamma0": ("gamma = 0", {"gamma": 0.0}),
    "mu0_gamma0": ("mu = 0, gamma = 0", {"mu": 0.0, "gamma": 0.0}),
}
#: the law the studies run (the thesis's)
LAW = "gaebler"


def study_path(bed: str, variant: str, spin: int, case: int, v: float) -> str:
    return f"results/studies/friction/{bed}/{variant}/spin{int(spin)}/case{int(case)}/v{speed_token(v)}/summary.json"


def variant_impact(settings: Settings, bed: str, variant: str, spin, case, v) -> Impact:
    """The configured impact on ``bed`` with the variant's materials and spin switch."""
    if variant not in VARIANTS:
        raise InputError(f"study variant {variant!r}: known are {', '.join(VARIANTS)}")
    check_target_number("spin", str(spin), f"study impact {bed}/{variant}/spin{spin}")
    change = VARIANTS[variant][1]
    imp = settings.impact(LAW, bed, settings.cfg["beds"]["incident"], case, v)
    st, b = imp.settling, imp.settling.bed

    def vary(m):
        return dataclasses.replace(m, **change) if m is not None else None

    new_bed = dataclasses.replace(b, material=vary(b.material), wall=vary(b.wall), bottom=vary(b.bottom))
    new_st = dataclasses.replace(st, bed=new_bed, incident=vary(st.incident), spin=bool(int(spin)))
    return dataclasses.replace(imp, settling=new_st, incident=vary(imp.projectile))


def impacts(settings: Settings) -> list[str]:
    """The study's impact summaries: every bed height, variant, spin switch and speed."""
    f = settings.cfg["studies"]["friction"]
    return [
        study_path(settings.bed_label(n), var, spin, f["case"], v)
        for n in f["layers"]
        for var in VARIANTS
        for spin in (0, 1)
        for v in f["speeds"]
    ]


def targets() -> list[str]:
    """What the study makes: its table and figure (:mod:`postprocess.studies`)."""
    return ["results/studies/friction_adhesion.csv", "results/figures/study_friction_adhesion.png"]
