"""The contact laws side by side: the thesis law, stock hertz, hooke and thornton_ning, and the
chapter-2 models (two-body model of 2.1/Appendix A; spring-damper of Appendix B).

The stock laws get the thesis law's two-particle restitution at a reference speed
(config ``stock_restitution: calibrated``), so all laws agree there and differ in how
they depend on speed and on the bed.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle

from liggghts_inputs.physics import laws

from . import thesis, twobody
from .dump import read_dump, run_dump
from .png import save_figure

#: each law's colour, marker and label (the registry's)
LAW_STYLE = {name: dict(law.style) for name, law in laws.LAWS.items()}


def _json(p):
    return json.loads(Path(p).read_text())


def restitution_figure(settings, paths, png: Path, csv: Path):
    """Restitution vs impact speed for each pair, every law, the two-body model and the
    spring-damper model (constant e, the value the stock laws were given)."""
    rows = []
    for p in paths:
        s = _json(p)
        par = s["parameters"]
        rows.append(
            {
                "law": par["law"],
                "pair": par["pair"],
                "wall": par["bodies"] == "sphere-wall",
                "v_mps": par["v_mps"],
                "restitution": s["restitution"],
                "given_restitution": _given(par),
                "engine_failure": s.get("engine_failure"),
            }
        )
    df = pd.DataFrame(rows).sort_values(["pair", "law", "v_mps"])
    pairs = list(dict.fromkeys(df.pair))
    fig, axes = plt.subplots(1, len(pairs), figsize=(5.2 * len(pairs), 4.4), squeeze=False, layout="constrained")
    model_rows = []
    for ax, label in zip(axes[0], pairs):
        g = df[df.pair == label]
        wall = bool(g.wall.iloc[0])
        pair = settings.pair(label, wall=wall)
        for law, gl in g.groupby("law"):
            st = LAW_STYLE[law]
            ax.plot(gl.v_mps, gl.restitution, ls="-", color=st["color"], marker=st["marker"], ms=4, label=st["label"])
        vv = np.geomspace(g.v_mps.min(), g.v_mps.max(), 80)
        e2 = [twobody.collide(pair, v).e for v in vv]
        ax.plot(vv, e2, "k:", label="two-body model (eq 2.5)")
        given = g[g.law == "hooke"].given_restitution.dropna()
        if len(given):
            ax.axhline(
                given.iloc[0], color="grey", ls="--", lw=1, label=f"spring-damper (App. B), e = {given.iloc[0]:.3f}"
            )
        if label == "steel-perspex":
            ax.axhline(thesis.EXPERIMENT_BAND[0][0], color="grey", lw=5, alpha=0.3, label="experiment, 0 layers ≈ 0.80")
        model_rows.append(pd.DataFrame({"law": "two-body", "pair": label, "v_mps": vv, "restitution": e2}))
        ax.set_xscale("log")
        ax.set_ylim(0, 1.05)
        ax.set_xlabel("impact speed [m/s]")
        ax.set_ylabel("coefficient of restitution")
        ax.set_title(label + (" (wall)" if wall else ""))
        ax.legend(fontsize=7)
    fig.suptitle(
        f"Restitution per contact law (stock laws calibrated to the thesis law at "
        f"{settings.cfg['restitution_reference_speed']:g} m/s)"
    )
    save_figure(fig, png, dpi=130)
    plt.close(fig)
    pd.concat([df] + model_rows, ignore_index=True).to_csv(csv, index=False, float_format="%.6g")


def _given(par):
    """The restitution a stock law was given for the pair of atom types 1-2 (sphere-sphere) or 1-3 (wall)."""
    e = par.get("stock_restitution")
    if isinstance(e, (int, float)):
        return float(e)
    if isinstance(e, (list, tuple)):
        return float(e[0][2] if par["bodies"] == "sphere-wall" else e[0][1])
    return None


def velocity_ratio_figure(settings, paths, png: Path, csv: Path):
    """Velocity ratio vs speed for every bed (rows) and case (columns), all laws overlaid."""
    rows = []
    for p in paths:
        s = _json(p)
        rows.append(
            {
                "law": s["law"],
                "layers": s["layers"],
                "case": s["case"],
                "v_mps": s["v_mps"],
                "velocity_ratio": s["velocity_ratio"],
                "remainder_over_incident": (s["energy"]["remainder_J"] / s["energy"]["incident_in_J"])
                if s["energy"]["remainder_J"] is not None
                else None,
            }
        )
    df = pd.DataFrame(rows).sort_values(["layers", "case", "law", "v_mps"])
    layers, cases = sorted(df.layers.unique(), reverse=True), sorted(df.case.unique())
    empty = {law for law, g in df.groupby("law") if g.velocity_ratio.isna().all()}
    fig, axes = plt.subplots(
        len(layers),
        len(cases),
        figsize=(4.6 * len(cases), 3.4 * len(layers)),
        squeeze=False,
        sharex=True,
        sharey=True,
        layout="constrained",
    )
    for r, n in enumerate(layers):
        for c, case in enumerate(cases):
            ax = axes[r, c]
            lo, hi = thesis.EXPERIMENT_BAND[n]
            ax.axhspan(lo, hi, color="grey", alpha=0.25)
            for law, g in df[(df.layers == n) & (df.case == case)].groupby("law"):
                st = LAW_STYLE[law]
                label = st["label"] + (" (no valid run: see its summaries)" if law in empty else "")
                ax.plot(g.v_mps, g.velocity_ratio, "-", color=st["color"], marker=st["marker"], ms=3, label=label)
            pts = thesis.DEM_VELOCITY_RATIO.get((n, case), {})
            if pts:
                ax.plot(list(pts), list(pts.values()), "k*", ms=10, mfc="none", label="thesis DEM")
            ax.set_title(f"{n} layers, case {case}", fontsize=9)
            ax.set_ylim(0, 0.9)
            if r == len(layers) - 1:
                ax.set_xlabel("incident velocity [m/s]")
            if c == 0:
                ax.set_ylabel("velocity ratio $v_{z,\\mathrm{out}}/v_\\mathrm{in}$ (vertical)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Velocity ratio on the nylon beds per contact law (grey: experiment)")
    save_figure(fig, png, dpi=120)
    plt.close(fig)
    df.to_csv(csv, index=False, float_format="%.6g")


def steel_bed_figure(settings, table_csv: Path, png: Path):
    """The steel bed's incident contact time and force propagation speed per law, beside the thesis."""
    t = pd.read_csv(table_csv)
    keys = [
        ("incident contact time [ms]", "incident contact time [ms]"),
        ("force propagation speed [m/s]", "force propagation speed [m/s]"),
        ("rebound velocity [m/s]", "rebound velocity [m/s]"),
    ]
    fig, axes = plt.subplots(1, len(keys), figsize=(13, 3.8), layout="constrained")
    for ax, (key, title) in zip(axes, keys):
        sub = t[t.observable == key]
        laws = list(sub.law)
        ax.bar(range(len(laws)), sub.project, color=[LAW_STYLE[law]["color"] for law in laws])
        failed = sorted(set(t[t.observable == "engine failure"].law))
        ax.set_xticks(range(len(laws)), laws, fontsize=8)
        if failed:
            ax.set_xlabel("engine failure (not shown): " + ", ".join(failed), fontsize=7)
        dem, exp = sub.thesis_dem.iloc[0], sub.experiment.iloc[0]
        if pd.notna(dem):
            ax.axhline(dem, color="k", ls="--", label=f"thesis DEM {dem:g}")
        if pd.notna(exp):
            ax.axhline(exp, color="grey", ls=":", lw=2, label=f"experiment {exp:g}")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7)
    fig.suptitle("Steel bed (Fig 4.11) per contact law")
    save_figure(fig, png, dpi=130)
    plt.close(fig)


def snapshot_figure(settings, paths: dict, png: Path):
    """The bed 8 ms after a 4.5 m/s impact, one panel per law."""
    fig, axes = plt.subplots(
        len(paths), 1, figsize=(11, 2.4 * len(paths)), squeeze=False, sharex=True, layout="constrained"
    )
    for ax, (law, p) in zip(axes[:, 0], paths.items()):
        s = _json(p)
        bed = settings.bed(s["bed"])
        if s.get("engine_failure"):
            failure = s["engine_failure"].splitlines()[-1][:80]
            ax.text(
                0.5,
                0.5,
                f"{LAW_STYLE[law]['label']}: engine failure ({failure})",
                transform=ax.transAxes,
                ha="center",
                fontsize=8,
            )
            ax.set_axis_off()
            continue
        fr = read_dump(run_dump(p, "dump.frames"))
        i = len(fr.steps) - 1
        patches = [Circle((x, z), r) for x, z, r in zip(fr["x"][i], fr["z"][i], fr["radius"][i])]
        colours = ["black" if t == 2 else "#e8e4d8" for t in fr["type"][i]]
        ax.add_collection(PatchCollection(patches, facecolor=colours, edgecolor="k", linewidth=0.2))
        ax.set_xlim(0, bed.container_width)
        ax.set_ylim(0, bed.top_z + 8 * bed.d)
        ax.set_aspect("equal")
        ax.set_yticks([])
        t_ms = 1e3 * (fr.steps[i] - fr.steps[0]) * s["dt_s"]
        ax.set_title(f"{LAW_STYLE[law]['label']}: t = {t_ms:.1f} ms", fontsize=9)
    fig.suptitle("The bed 8 ms after impact per contact law")
    save_figure(fig, png, dpi=120)
    plt.close(fig)


# long: one block of rows per compared observable (restitution, bed ratios, bed energy, steel bed), then the
#   wide table and its HTML
def comparison_table(settings, restitution_csv: Path, ratio_csv: Path, steel_csv: Path, csv: Path, html: Path):
    """law_comparison.csv: every observable per law with the thesis's DEM and experimental values."""
    speeds = settings.cfg["comparison"]["table_speeds"]
    rows = []
    r = pd.read_csv(restitution_csv)
    r = r[r.law.isin(LAW_STYLE)]
    for (pair, law), g in r.groupby(["pair", "law"]):
        for v in speeds:
            hit = g[np.isclose(g.v_mps, v)]
            if len(hit):
                exp = thesis.EXPERIMENT_BAND[0][0] if pair == "steel-perspex" else None
                rows.append(
                    {
                        "observable": f"restitution {pair} at {v:g} m/s",
                        "law": law,
                        "value": hit.restitution.iloc[0],
                        "thesis_dem": None,
                        "experiment": exp,
                    }
                )
    b = pd.read_csv(ratio_csv)
    for (n, case, law), g in b.groupby(["layers", "case", "law"]):
        for v in speeds:
            hit = g[np.isclose(g.v_mps, v)]
            if len(hit):
                dem = thesis.DEM_VELOCITY_RATIO.get((n, case), {}).get(float(v))
                lo, hi = thesis.EXPERIMENT_BAND[n]
                rows.append(
                    {
                        "observable": f"velocity ratio, {n} layers, case {case}, {v:g} m/s",
                        "law": law,
                        "value": hit.velocity_ratio.iloc[0],
                        "thesis_dem": dem,
                        "experiment": 0.5 * (lo + hi),
                    }
                )
        hit = g[np.isclose(g.v_mps, 4.5)]
        if len(hit) and case == 1:
            rows.append(
                {
                    "observable": f"energy left in the bed (in - out - bed kinetic) / in, {n} layers, case 1, 4.5 m/s",
                    "law": law,
                    "value": hit.remainder_over_incident.iloc[0],
                    "thesis_dem": None,
                    "experiment": None,
                }
            )
    st = pd.read_csv(steel_csv)
    for key in ("incident contact time [ms]", "rebound velocity [m/s]", "force propagation speed [m/s]"):
        for _, row in st[st.observable == key].iterrows():
            rows.append(
                {
                    "observable": f"steel bed: {key}",
                    "law": row.law,
                    "value": row.project,
                    "thesis_dem": row.thesis_dem if pd.notna(row.thesis_dem) else None,
                    "experiment": row.experiment if pd.notna(row.experiment) else None,
                }
            )
    out = pd.DataFrame(rows)
    out["deviation_from_thesis_dem"] = out.value - pd.to_numeric(out.thesis_dem)
    out["deviation_from_experiment"] = out.value - pd.to_numeric(out.experiment)
    csv.parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(csv, index=False, float_format="%.5g")
    wide = out.pivot_table(index="observable", columns="law", values="value", aggfunc="first", sort=False)
    ref = out.groupby("observable", sort=False)[["thesis_dem", "experiment"]].first()
    wide = wide.join(ref)
    html.write_text(
        "<html><body><h2>Contact laws side by side</h2>"
        "<p>Values per law beside the thesis's DEM values and the experiment (the latter: the middle "
        "of the experimental band for the beds). Deviations are in law_comparison.csv.</p>"
        + wide.to_html(float_format=lambda x: f"{x:.4g}", na_rep="")
        + "</body></html>\n"
    )
    return out
