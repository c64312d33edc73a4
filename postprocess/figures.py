"""The single-collision figures (thesis Figs 4.1, 4.4, 4.5 and restitution vs speed).

Every function takes the checked settings, the collision summaries it plots,
and writes a PNG and the CSV of the numbers behind it.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from liggghts_inputs.physics import (
    laws,
    theory,
)

from . import twobody
from .png import save_figure

#: each law's points (the registry's marker and label; a stock law's markers open): each pair has its colour
LAW_STYLE = {
    name: dict(
        marker=law.style["marker"],
        ls="none",
        **({"mfc": "none"} if law.stock else {}),
        label=f"DEM, {law.label}",
    )
    for name, law in laws.LAWS.items()
}
PAIR_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]


def load_summaries(paths) -> pd.DataFrame:
    """One row per summary: law, pair, v, the scalar results, and the run directory."""
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        par = s["parameters"]
        rows.append(
            {
                "law": par["law"],
                "pair": par["pair"],
                "v_mps": par["v_mps"],
                "contact_time_s": s["contact_time_s"],
                "restitution": s["restitution"],
                "max_overlap_m": s["max_overlap_m"],
                "max_force_N": s["max_force_N"],
                "plastic_overlap_m": s["plastic_overlap_m"],
                "yielded": s["yielded"],
                "closure_rel": s["energy"]["closure_rel"],
                "run_dir": str(Path(p).parent),
            }
        )
    return pd.DataFrame(rows).sort_values(["pair", "law", "v_mps"]).reset_index(drop=True)


def _save(fig, png: Path, df: pd.DataFrame, csv: Path):
    png.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, png, dpi=130, bbox_inches="tight")
    plt.close(fig)
    df.to_csv(csv, index=False, float_format="%.8g")


def contact_time_figure(settings, paths, png: Path, csv: Path):
    """Fig 4.1: contact time vs incident speed, DEM points on the eq 4.4 curves."""
    df = load_summaries(paths)
    df["contact_time_eq4_4_s"] = [theory.hertz_contact_time(settings.pair(p), v) for p, v in zip(df.pair, df.v_mps)]
    df["ratio_to_eq4_4"] = df.contact_time_s / df.contact_time_eq4_4_s
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True, height_ratios=[2, 1])
    vv = np.linspace(0.3, max(df.v_mps.max(), 1.0), 200)
    for colour, (label, g) in zip(PAIR_COLOURS, df.groupby("pair", sort=False)):
        pair = settings.pair(label)
        ax.plot(vv, [1e6 * theory.hertz_contact_time(pair, v) for v in vv], color=colour, label=f"{label}: eq 4.4")
        for law, gl in g.groupby("law"):
            st = dict(LAW_STYLE[law])
            st["label"] = f"{label}: {st['label']}"
            ax.plot(gl.v_mps, 1e6 * gl.contact_time_s, color=colour, **st)
            axr.plot(gl.v_mps, gl.ratio_to_eq4_4, color=colour, **{k: v for k, v in st.items() if k != "label"})
    ax.set_ylabel("contact time [µs]")
    ax.set_title("Fig 4.1: contact time of two colliding particles")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    axr.axhline(1.0, color="k", lw=0.8)
    axr.set_ylabel("DEM / eq 4.4")
    axr.set_xlabel("incident velocity [m/s]")
    _save(fig, png, df.drop(columns="run_dir"), csv)


def _timeseries(summary_path: Path) -> tuple[dict, pd.DataFrame]:
    s = json.loads(Path(summary_path).read_text())
    return s, pd.read_csv(Path(summary_path).parent / "timeseries.csv.gz")


def _in_contact(ts: pd.DataFrame, margin: int = 3) -> pd.DataFrame:
    idx = np.nonzero(ts.overlap_m.to_numpy() > 0)[0]
    lo, hi = max(idx[0] - margin, 0), min(idx[-1] + margin, len(ts) - 1)
    return ts.iloc[lo : hi + 1]


def force_overlap_figure(settings, paths, png: Path, csv: Path):
    """Fig 4.4: contact force vs overlap, one panel per impact speed."""
    fig, axes = plt.subplots(1, len(paths), figsize=(5.2 * len(paths), 4.2), squeeze=False)
    frames = []
    for ax, p in zip(axes[0], paths):
        s, ts = _timeseries(p)
        ts = _in_contact(ts)
        v, label = s["parameters"]["v_mps"], s["parameters"]["pair"]
        kind = "elastic-plastic" if s["yielded"] else "elastic"
        ax.plot(1e6 * ts.overlap_m.clip(lower=0), ts.normal_force_N, "-", lw=1.2, label="DEM (gaebler)")
        ax.axvline(1e6 * s["elastic_limit_overlap_m"], color="grey", ls=":", label="δ_el (eq 4.8)")
        if s["yielded"] and s["plastic_overlap_m"]:
            ax.axvline(1e6 * s["plastic_overlap_m"], color="tab:red", ls="--", label="δ_p measured")
        ax.set_title(f"{label}, {v:g} m/s ({kind})")
        ax.set_xlabel("overlap δ [µm]")
        ax.set_ylabel("contact force [N]")
        ax.legend(fontsize=8)
        frames.append(pd.DataFrame({"v_mps": v, "overlap_m": ts.overlap_m, "normal_force_N": ts.normal_force_N}))
    fig.suptitle("Fig 4.4: force vs overlap")
    _save(fig, png, pd.concat(frames), csv)


def energy_figure(settings, paths, png: Path, csv: Path):
    """Fig 4.5: kinetic, elastic and plastic energy vs time, one panel per impact speed."""
    fig, axes = plt.subplots(1, len(paths), figsize=(5.2 * len(paths), 4.2), squeeze=False)
    frames = []
    for ax, p in zip(axes[0], paths):
        s, ts = _timeseries(p)
        ts = _in_contact(ts, margin=20)
        t0 = s["contact_start_s"]
        t_us = 1e6 * (ts.t_s - t0)
        total = ts.kinetic_J + ts.elastic_J + ts.plastic_J
        ke0 = s["energy"]["kinetic_in_J"]
        for col, lab in [("kinetic_J", "kinetic"), ("elastic_J", "elastic"), ("plastic_J", "plastic")]:
            ax.plot(t_us, 1e3 * ts[col], label=lab)
        ax.plot(t_us, 1e3 * total, "k--", lw=0.8, label="sum")
        v = s["parameters"]["v_mps"]
        ax.set_title(f"{s['parameters']['pair']}, {v:g} m/s: closure {s['energy']['closure_rel']:.1e} of E_kin")
        ax.set_xlabel("time after first contact [µs]")
        ax.set_ylabel("energy [mJ]")
        ax.set_ylim(bottom=0, top=1.1e3 * ke0)
        ax.legend(fontsize=8)
        frames.append(
            pd.DataFrame(
                {
                    "v_mps": v,
                    "t_s": ts.t_s,
                    "kinetic_J": ts.kinetic_J,
                    "elastic_J": ts.elastic_J,
                    "plastic_J": ts.plastic_J,
                }
            )
        )
    fig.suptitle("Fig 4.5: energies during the collision")
    _save(fig, png, pd.concat(frames), csv)


def restitution_figure(settings, paths, png: Path, csv: Path):
    """Restitution vs speed: DEM (thesis law, stock hertz) and the two-body model (2.1, App. A)."""
    df = load_summaries(paths)
    fig, ax = plt.subplots(figsize=(7, 4.8))
    rows = [df[["pair", "law", "v_mps", "restitution"]].assign(model=lambda d: "DEM " + d.law)]
    vv = np.geomspace(0.05, max(df.v_mps.max(), 1.0), 120)
    for colour, (label, g) in zip(PAIR_COLOURS, df.groupby("pair", sort=False)):
        pair = settings.pair(label)
        e_tb = [twobody.collide(pair, v).e for v in vv]
        ax.plot(vv, e_tb, color=colour, label=f"{label}: two-body model (eq 2.5)")
        rows.append(pd.DataFrame({"pair": label, "law": "", "v_mps": vv, "restitution": e_tb, "model": "two-body"}))
        ax.axvline(theory.limiting_elastic_velocity(pair), color=colour, ls=":", lw=0.8)
        for law, gl in g.groupby("law"):
            st = dict(LAW_STYLE[law])
            st["label"] = f"{label}: {st['label']}"
            ax.plot(gl.v_mps, gl.restitution, color=colour, **st)
    ax.set_xscale("log")
    ax.set_xlabel("incident velocity [m/s]  (dotted: limiting elastic velocity, eq 4.20)")
    ax.set_ylabel("coefficient of restitution e")
    ax.set_ylim(0, 1.05)
    ax.set_title("Normal restitution of two particles")
    ax.legend(fontsize=7)
    _save(fig, png, pd.concat(rows, ignore_index=True), csv)
