"""Studies outside the thesis's own runs, as Snakemake targets on the pipeline's settled beds.

`friction` (rule ``study_friction``, config ``studies.friction``): the velocity ratio of impacts on
the pipeline's own settled thesis-law beds (results/beds/gaebler/<bed>/) with the configured
materials, with friction off (mu = 0), adhesion off (gamma = 0) and both off, each with spin off
(the thesis) and on. Only the impact uses the changed materials; the bed is the one every other
figure uses, settled once with the configured ones. Writes results/studies/friction_adhesion.csv
and results/figures/study_friction_adhesion.png:

    .venv/bin/snakemake --cores 2 results/studies/friction_adhesion.csv

It shows which parts of the contact law the bed's velocity ratio is sensitive to (README).
"""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from . import thesis  # noqa: E402
from .config import Settings, speed_token  # noqa: E402
from .impact import Impact  # noqa: E402
from .materials import InputError  # noqa: E402

#: variant token (in the target path) -> (label, change of every material's properties)
VARIANTS = {"configured": ("as configured", {}), "mu0": ("mu = 0", {"mu": 0.0}),
            "gamma0": ("gamma = 0", {"gamma": 0.0}), "mu0_gamma0": ("mu = 0, gamma = 0", {"mu": 0.0, "gamma": 0.0})}
#: the law the studies run (the thesis's)
LAW = "gaebler"


def study_path(bed: str, variant: str, spin: int, case: int, v: float) -> str:
    return f"results/studies/friction/{bed}/{variant}/spin{int(spin)}/case{int(case)}/v{speed_token(v)}/summary.json"


def variant_impact(settings: Settings, bed: str, variant: str, spin, case, v) -> Impact:
    """The configured impact on ``bed`` with the variant's materials and spin switch."""
    if variant not in VARIANTS:
        raise InputError(f"study variant {variant!r}: known are {', '.join(VARIANTS)}")
    if str(spin) not in ("0", "1"):
        raise InputError(f"study spin {spin!r}: 0 (off, the thesis) or 1 (on)")
    change = VARIANTS[variant][1]
    imp = settings.impact(LAW, bed, settings.cfg["beds"]["incident"], case, v)
    st, b = imp.settling, imp.settling.bed

    def vary(m):
        return dataclasses.replace(m, **change) if m is not None else None
    new_bed = dataclasses.replace(b, material=vary(b.material), wall=vary(b.wall), bottom=vary(b.bottom))
    new_st = dataclasses.replace(st, bed=new_bed, incident=vary(st.incident), spin=bool(int(spin)))
    return dataclasses.replace(imp, settling=new_st, incident=vary(imp.projectile))


def study_targets(settings: Settings) -> list[str]:
    f = settings.cfg["studies"]["friction"]
    return [study_path(settings.bed_label(n), var, spin, f["case"], v) for n in f["layers"]
            for var in VARIANTS for spin in (0, 1) for v in f["speeds"]]


def friction_outputs(settings: Settings, paths, csv: Path, png: Path) -> pd.DataFrame:
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        variant = Path(p).parts[-5]
        rows.append({"variant": VARIANTS[variant][0], "spin": bool(s["parameters"]["spin"]), "layers": s["layers"],
                     "case": s["case"], "v_mps": s["v_mps"], "velocity_ratio": s["velocity_ratio"],
                     "speed_ratio": s["speed_ratio"],
                     "thesis_dem": thesis.DEM_VELOCITY_RATIO.get((s["layers"], s["case"]), {}).get(s["v_mps"])})
    df = pd.DataFrame(rows).sort_values(["layers", "variant", "spin", "v_mps"], ascending=[False, True, True, True])
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(csv, index=False, float_format="%.4f")
    layers = sorted(df.layers.unique(), reverse=True)
    fig, axes = plt.subplots(1, len(layers), figsize=(4.3 * len(layers), 4.2), sharey=True, layout="constrained",
                             squeeze=False)
    labels = [lab for lab, _ in VARIANTS.values()]
    for ax, n in zip(axes[0], layers):
        g = df[df.layers == n]
        for (v, spin), gg in g.groupby(["v_mps", "spin"]):
            gg = gg.set_index("variant").reindex(labels)
            ax.plot(range(len(labels)), gg.velocity_ratio, "o-" if not spin else "s--", ms=5,
                    label=f"{v:g} m/s, spin {'on' if spin else 'off'}")
            dem = thesis.DEM_VELOCITY_RATIO.get((n, int(g.case.iloc[0])), {}).get(v)
            if dem is not None and not spin:
                ax.axhline(dem, color="grey", ls=":", lw=1)
                ax.text(len(labels) - 1, dem, f"thesis DEM {v:g} m/s", fontsize=7, va="bottom", ha="right",
                        color="grey")
        ax.set_xticks(range(len(labels)), labels, rotation=20, fontsize=8)
        ax.set_title(f"{n} layers, case {int(g.case.iloc[0])}", fontsize=10)
    axes[0, 0].set_ylabel("velocity ratio $v_{z,\\mathrm{out}}/v_\\mathrm{in}$ (vertical)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Friction and adhesion of the thesis law on the nylon beds (impacts on the pipeline's settled beds)",
                 fontsize=10)
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return df
