"""The gap ledger's table and figure (its runs are planned by :mod:`liggghts_inputs.studies.ledger`).

``results/tables/ledger.csv``: one row per entry, bed height, case and speed: the velocity ratio
(mean, standard deviation and number of beds where an entry is an ensemble), its change against
the reference entry, the thesis's DEM value where the text quotes one, and the experiment's band.

``results/tables/ledger_vs_thesis.csv``: how close each entry gets to the thesis: its deviation
from every DEM value the thesis quotes (9 / 7 / 5 layers at 1 m/s, the 8 m/s values, case 3 on 7
and 5 layers, the 9-layer case differences), the largest of them, whether all lie within
``TOLERANCE``; and how far its case-1 ratios lie outside the experiment's bands.

``results/figures/ledger.png``: one panel per bed height; each entry's case-1 ratio at each
speed, beside the thesis's DEM values (lines) and the experiment's band (shaded).
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from . import thesis
from .png import save_figure

#: an entry "reproduces" the thesis's DEM when every quoted value is matched within this
TOLERANCE = 0.03
REFERENCE = "reference"


def load(paths) -> pd.DataFrame:
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        led = s["ledger"]
        rows.append(
            {
                "entry": led["entry"],
                "item": led["item"],
                "label": led["label"],
                "bed": s["bed"],
                "layers": s["layers"],
                "case": s["case"],
                "v_mps": s["v_mps"],
                "velocity_ratio": s["velocity_ratio"],
                "shared_run": led["shared_run"],
            }
        )
    return pd.DataFrame(rows)


def table(df: pd.DataFrame) -> pd.DataFrame:
    """Per entry, bed height, case and speed: mean, sd and count of the ratio over the entry's beds."""
    keys = ["item", "entry", "label", "layers", "case", "v_mps"]
    t = (
        df.groupby(keys, sort=False)["velocity_ratio"]
        .agg(["mean", "std", "count"])
        .reset_index()
        .rename(columns={"mean": "velocity_ratio", "std": "velocity_ratio_sd", "count": "beds"})
    )
    ref = t[t.entry == REFERENCE].set_index(["layers", "case", "v_mps"])["velocity_ratio"]
    t["change_vs_reference"] = [
        r - ref.get((n, c, v), np.nan) for r, n, c, v in zip(t.velocity_ratio, t.layers, t.case, t.v_mps)
    ]
    t["thesis_dem"] = [
        thesis.DEM_VELOCITY_RATIO.get((n, c), {}).get(float(v)) for n, c, v in zip(t.layers, t.case, t.v_mps)
    ]
    t["experiment_low"] = [thesis.EXPERIMENT_BAND.get(n, (None, None))[0] for n in t.layers]
    t["experiment_high"] = [thesis.EXPERIMENT_BAND.get(n, (None, None))[1] for n in t.layers]
    order = {e: i for i, e in enumerate(dict.fromkeys(df.entry))}
    return t.sort_values(
        ["item", "entry", "layers", "case", "v_mps"],
        key=lambda c: c.map(order) if c.name == "entry" else (-c if c.name == "layers" else c),
        kind="stable",
    ).reset_index(drop=True)


def versus_thesis(t: pd.DataFrame) -> pd.DataFrame:
    """How close each entry gets to the thesis's DEM values and the experiment's bands."""
    rows = []
    for (item, entry, label), g in t.groupby(["item", "entry", "label"], sort=False):
        r = g.set_index(["layers", "case", "v_mps"])["velocity_ratio"]
        row = {"item": item, "entry": entry, "label": label}
        devs = []
        for (n, c), by_v in thesis.DEM_VELOCITY_RATIO.items():
            for v, dem in by_v.items():
                if (n, c, v) in r.index:
                    dev = float(r[(n, c, v)] - dem)
                    row[f"dem_{n}L_case{c}_{v:g}mps"] = dev
                    devs.append(abs(dev))
        for c, (lo, hi) in thesis.DEM_CASE_DIFFERENCE_9.items():
            diff = [
                r[(9, 1, v)] - r[(9, c, v)]
                for v in sorted({v for (_, _, v) in r.index})
                if (9, 1, v) in r.index and (9, c, v) in r.index
            ]
            if diff:
                d = float(np.mean(diff))
                dev = d - lo if d < lo else (d - hi if d > hi else 0.0)
                row[f"dem_9L_case1_minus_case{c}"] = dev
                devs.append(abs(dev))
        row["dem_max_abs_deviation"] = max(devs) if devs else None
        row["reproduces_dem"] = bool(devs) and max(devs) <= TOLERANCE
        outside = []
        for n, (lo, hi) in thesis.EXPERIMENT_BAND.items():
            case1 = g[(g.layers == n) & (g.case == 1)].velocity_ratio.to_numpy()
            if len(case1):
                dist = np.maximum(lo - case1, 0) + np.maximum(case1 - hi, 0)
                row[f"experiment_{n}L_max_outside"] = float(dist.max())
                outside.append(float(dist.max()))
        row["experiment_max_outside"] = max(outside) if outside else None
        row["within_experiment"] = bool(outside) and max(outside) <= TOLERANCE
        rows.append(row)
    return pd.DataFrame(rows)


SPEED_MARKERS = ["o", "^", "s", "D", "v", "P", "X", "*"]


def figure(t: pd.DataFrame, png: Path, case: int = 1, speeds=None) -> None:
    """``speeds``: the ones drawn (default: every speed in the table)."""
    layers = sorted(t.layers.unique(), reverse=True)
    entries = list(dict.fromkeys(zip(t.item, t.entry, t.label)))
    speeds = sorted(float(v) for v in (speeds or t.v_mps.unique()))
    colours = plt.get_cmap("viridis")(np.linspace(0.0, 0.85, len(speeds)))
    fig, axes = plt.subplots(
        1,
        len(layers),
        figsize=(3.6 * len(layers) + 2.4, 0.28 * len(entries) + 1.6),
        sharey=True,
        layout="constrained",
        squeeze=False,
    )
    y = np.arange(len(entries))[::-1]
    for ax, n in zip(axes[0], layers):
        lo, hi = thesis.EXPERIMENT_BAND.get(n, (None, None))
        if lo is not None:
            ax.axvspan(lo, hi, color="tab:orange", alpha=0.18, lw=0, label="experiment (Figs 3.17, 3.18)")
        for v, col, mk in zip(speeds, colours, SPEED_MARKERS):
            dem = thesis.DEM_VELOCITY_RATIO.get((n, case), {}).get(float(v))
            if dem is not None:
                ax.axvline(dem, color=col, ls="--", lw=1.2, label=f"thesis DEM, {v:g} m/s")
            g = t[(t.layers == n) & (t.case == case) & (t.v_mps == v)].set_index("entry")
            x = [g.velocity_ratio.get(e, np.nan) for _, e, _ in entries]
            sd = [g.velocity_ratio_sd.get(e, np.nan) for _, e, _ in entries]
            ax.errorbar(x, y, xerr=np.nan_to_num(sd), fmt=mk, color=col, ms=5, capsize=2, lw=1, label=f"{v:g} m/s")
        ref = t[(t.entry == REFERENCE) & (t.layers == n) & (t.case == case)]
        for v in ref.v_mps:
            ax.axvline(float(ref[ref.v_mps == v].velocity_ratio.iloc[0]), color="grey", lw=0.5, alpha=0.6)
        ax.set_title(f"{n} layers, case {case}", fontsize=10)
        ax.set_xlabel("velocity ratio $v_\\mathrm{out}/v_\\mathrm{in}$")
        ax.grid(axis="x", alpha=0.3)
    axes[0, 0].set_yticks(y, [f"{item}. {label}" for item, _, label in entries], fontsize=8)
    handles, labels = axes[0, -1].get_legend_handles_labels()
    fig.legend(
        dict(zip(labels, handles)).values(), dict(zip(labels, handles)).keys(), loc="outside right center", fontsize=8
    )
    fig.suptitle(
        "Gap ledger: the nylon beds under each hypothesis (thesis law; grey lines: this package as configured)",
        fontsize=10,
    )
    save_figure(fig, png, dpi=130)
    plt.close(fig)


def outputs(paths, csv: Path, versus: Path, png: Path, speeds=None) -> tuple[pd.DataFrame, pd.DataFrame]:
    t = table(load(paths))
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    t.to_csv(csv, index=False, float_format="%.4f")
    vs = versus_thesis(t)
    vs.to_csv(versus, index=False, float_format="%.4f")
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    figure(t, png, speeds=speeds)
    return t, vs
