"""The studies' tables and figures (their runs are planned by :mod:`liggghts_inputs.studies.friction`).

`friction`: the velocity ratio of impacts on the pipeline's own settled thesis-law beds with friction
off (mu = 0), adhesion off (gamma = 0) and both off, each with spin off (the thesis) and on:
results/studies/friction_adhesion.csv and results/figures/study_friction_adhesion.png.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from liggghts_inputs.studies.friction import VARIANTS

from . import thesis
from .png import save_figure


def friction_outputs(paths, csv: Path, png: Path) -> pd.DataFrame:
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        variant = Path(p).parts[-5]
        rows.append(
            {
                "variant": VARIANTS[variant][0],
                "spin": bool(s["parameters"]["spin"]),
                "layers": s["layers"],
                "case": s["case"],
                "v_mps": s["v_mps"],
                "velocity_ratio": s["velocity_ratio"],
                "speed_ratio": s["speed_ratio"],
                "thesis_dem": thesis.DEM_VELOCITY_RATIO.get((s["layers"], s["case"]), {}).get(s["v_mps"]),
            }
        )
    df = pd.DataFrame(rows).sort_values(["layers", "variant", "spin", "v_mps"], ascending=[False, True, True, True])
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(csv, index=False, float_format="%.4f")
    layers = sorted(df.layers.unique(), reverse=True)
    fig, axes = plt.subplots(
        1, len(layers), figsize=(4.3 * len(layers), 4.2), sharey=True, layout="constrained", squeeze=False
    )
    labels = [lab for lab, _ in VARIANTS.values()]
    for ax, n in zip(axes[0], layers):
        g = df[df.layers == n]
        for (v, spin), gg in g.groupby(["v_mps", "spin"]):
            gg = gg.set_index("variant").reindex(labels)
            ax.plot(
                range(len(labels)),
                gg.velocity_ratio,
                "o-" if not spin else "s--",
                ms=5,
                label=f"{v:g} m/s, spin {'on' if spin else 'off'}",
            )
            dem = thesis.DEM_VELOCITY_RATIO.get((n, int(g.case.iloc[0])), {}).get(v)
            if dem is not None and not spin:
                ax.axhline(dem, color="grey", ls=":", lw=1)
                ax.text(
                    len(labels) - 1, dem, f"thesis DEM {v:g} m/s", fontsize=7, va="bottom", ha="right", color="grey"
                )
        ax.set_xticks(range(len(labels)), labels, rotation=20, fontsize=8)
        ax.set_title(f"{n} layers, case {int(g.case.iloc[0])}", fontsize=10)
    axes[0, 0].set_ylabel("velocity ratio $v_{z,\\mathrm{out}}/v_\\mathrm{in}$ (vertical)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(
        "Friction and adhesion of the thesis law on the nylon beds (impacts on the pipeline's settled beds)",
        fontsize=10,
    )
    save_figure(fig, png, dpi=130)
    plt.close(fig)
    return df
