"""Figures and tables of the bed impacts (thesis Figs 4.7-4.10, 4.12, G.1).

Each function takes the checked settings, the summaries (or sequence
summaries) it shows, and writes its PNG (and GIF) and the CSV behind it.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import imageio.v2 as imageio
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle

from . import thesis
from .dump import read_dump, run_dump
from .png import save_figure

CASE_STYLE = {
    1: dict(marker="o", color="tab:blue"),
    2: dict(marker="s", color="tab:orange"),
    3: dict(marker="^", color="tab:green"),
}
REGION_NAMES = {1: "region 1: moving up", 2: "region 2: moving down", 3: "region 3: not moving"}
REGION_COLOURS = {1: "tab:red", 2: "tab:blue", 3: "#dddddd"}


def load_impacts(paths) -> pd.DataFrame:
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        rows.append(
            {
                "law": s["law"],
                "bed": s["bed"],
                "layers": s["layers"],
                "case": s["case"],
                "v_mps": s["v_mps"],
                "velocity_ratio": s["velocity_ratio"],
                "rebound_velocity_mps": s["rebound_velocity_mps"],
                "speed_ratio": s["speed_ratio"],
                "rebound_speed_mps": s["rebound_speed_mps"],
                "n_contacts": s["n_contacts"],
                "bed_kinetic_energy_ratio": s["bed_kinetic_energy_ratio"],
                "settled_bed_ratio_to_incident": s["settled_bed_ratio_to_incident"],
            }
        )
    return pd.DataFrame(rows).sort_values(["law", "layers", "case", "v_mps"]).reset_index(drop=True)


def _ratio_panel(ax, df: pd.DataFrame, layers: int):
    lo, hi = thesis.EXPERIMENT_BAND[layers]
    ax.axhspan(lo, hi, color="grey", alpha=0.25, label=f"experiment, {layers} layers ({lo:.0%}–{hi:.0%})")
    for (law, case), g in df[df.layers == layers].groupby(["law", "case"]):
        st = CASE_STYLE[case]
        ax.plot(g.v_mps, g.velocity_ratio, ls="-", label=f"DEM {law}, case {case}", **st)
    for (n, case), pts in thesis.DEM_VELOCITY_RATIO.items():
        if n == layers:
            ax.plot(
                list(pts),
                list(pts.values()),
                ls="none",
                marker="*",
                ms=13,
                mfc="none",
                color=CASE_STYLE[case]["color"],
                label=f"thesis DEM, case {case}",
            )
    ax.set_xlabel("incident velocity [m/s]")
    ax.set_ylabel("velocity ratio $v_{z,\\mathrm{out}}/v_\\mathrm{in}$ (vertical)")
    ax.set_ylim(0, 0.9)
    ax.set_title(f"{layers} layers")
    ax.legend(fontsize=7, loc="upper right")


def velocity_ratio_figure(settings, paths, png: Path, csv: Path):
    """Figs 4.9 (9 layers) and 4.10 (7, 5 layers): velocity ratio vs incident velocity per case."""
    df = load_impacts(paths)
    layers = sorted(df.layers.unique(), reverse=True)
    fig, axes = plt.subplots(1, len(layers), figsize=(6.2 * len(layers), 4.6), squeeze=False)
    for ax, n in zip(axes[0], layers):
        _ratio_panel(ax, df, n)
    fig.suptitle("5 mm steel on a 42x1xn nylon bed: velocity ratio (thesis Fig 4.9/4.10)")
    save_figure(fig, png, dpi=130, bbox_inches="tight")
    plt.close(fig)
    df.to_csv(csv, index=False, float_format="%.6g")


# long: the thesis's quoted DEM values, case differences and experimental bands, each a block of rows beside
#   the project's
def ratio_table(settings, paths, csv: Path):
    """The project's velocity ratios beside the thesis's DEM values and the experimental bands."""
    df = load_impacts(paths)
    rows = []
    for (n, case), pts in thesis.DEM_VELOCITY_RATIO.items():
        for v, ref in pts.items():
            hit = df[(df.layers == n) & (df.case == case) & np.isclose(df.v_mps, v)]
            for _, r in hit.iterrows():
                rows.append(
                    {
                        "law": r.law,
                        "layers": n,
                        "case": case,
                        "v_mps": v,
                        "observable": "velocity ratio",
                        "project": r.velocity_ratio,
                        "thesis_dem": ref,
                        "deviation": r.velocity_ratio - ref,
                    }
                )
    for law, gl in df.groupby("law"):
        g9 = gl[gl.layers == 9]
        if len(g9):
            c1 = g9[g9.case == 1].set_index("v_mps").velocity_ratio
            for case, (lo, hi) in thesis.DEM_CASE_DIFFERENCE_9.items():
                cn = g9[g9.case == case].set_index("v_mps").velocity_ratio
                diff = (c1 - cn).dropna()
                rel = ((c1 - cn) / c1).dropna()
                # the thesis gives ratios in percent ("46 percent"), so "case 3 approximately 8 percent
                # lower" reads as 8 percentage points; the relative reading (8 % of case 1's ratio) is
                # listed beside it
                if len(diff):
                    rows.append(
                        {
                            "law": law,
                            "layers": 9,
                            "case": case,
                            "v_mps": np.nan,
                            "observable": f"case 1 minus case {case}, mean over speeds (percentage points)",
                            "project": diff.mean(),
                            "thesis_dem": 0.5 * (lo + hi),
                            "deviation": diff.mean() - 0.5 * (lo + hi),
                        }
                    )
                    rows.append(
                        {
                            "law": law,
                            "layers": 9,
                            "case": case,
                            "v_mps": np.nan,
                            "observable": f"(case 1 minus case {case}) / case 1, mean over speeds (relative reading)",
                            "project": rel.mean(),
                            "thesis_dem": 0.5 * (lo + hi),
                            "deviation": rel.mean() - 0.5 * (lo + hi),
                        }
                    )
        for n, (lo, hi) in thesis.EXPERIMENT_BAND.items():
            g = gl[gl.layers == n]
            if len(g):
                rows.append(
                    {
                        "law": law,
                        "layers": n,
                        "case": np.nan,
                        "v_mps": np.nan,
                        "observable": "velocity ratio, all cases and speeds: mean",
                        "project": g.velocity_ratio.mean(),
                        "experiment_low": lo,
                        "experiment_high": hi,
                        "deviation": g.velocity_ratio.mean() - 0.5 * (lo + hi),
                    }
                )
    out = pd.DataFrame(rows)
    out["case"] = out["case"].astype("Int64")
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(csv, index=False, float_format="%.4f")
    return out


def _sequence(summary_path: Path):
    s = json.loads(Path(summary_path).read_text())
    traj = read_dump(run_dump(summary_path, "dump.frames"))
    times_ms = 1e3 * (traj.steps - traj.steps[0]) * s["dt_s"]
    return s, traj, times_ms


def positions_figure(settings, summary_path: Path, png: Path, gif: Path):
    """Figs 4.7 / G.1: the bed every frame (8 ms) after impact, as a panel and a GIF (PyVista)."""
    from .render import render_sequence

    s, traj, times = _sequence(summary_path)
    bed = settings.bed(s["bed"])
    height = bed.top_z + 6 * bed.d
    title = f"{s['law']}, {s['bed']}, case {s['case']}, {s['v_mps']:g} m/s"
    with tempfile.TemporaryDirectory() as frames_dir:  # the frames live on in the GIF and the panel
        files = render_sequence(traj, times, Path(frames_dir), bed.container_width, height, title)
        images = [imageio.imread(f) for f in files]
    imageio.mimsave(gif, images, duration=0.6, loop=0)
    cols = 2
    rows = int(np.ceil(len(images) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(7 * cols, 2.2 * rows), squeeze=False)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.95, wspace=0.02, hspace=0.04)
    for ax in axes.flat:
        ax.axis("off")
    for ax, im in zip(axes.flat, images):
        ax.imshow(im)
    fig.suptitle(f"Bed after impact ({title}); thesis Fig {'4.7' if s['case'] == 1 else 'G.1'}")
    save_figure(fig, png, dpi=110, bbox_inches="tight")
    plt.close(fig)


def vectors_figure(settings, summary_path: Path, png: Path, csv: Path):
    """Fig 4.8: velocity vectors of all particles at each frame (0.05 ms) after impact."""
    s, traj, times = _sequence(summary_path)
    bed = settings.bed(s["bed"])
    frames = [i for i, t in enumerate(times) if t > 0]
    ztop = bed.top_z + 2 * bed.d
    fig, axes = plt.subplots(
        len(frames),
        1,
        figsize=(12, len(frames) * (12 * ztop / bed.container_width + 0.25)),
        squeeze=False,
        sharex=True,
        layout="constrained",
    )
    x, z = traj["x"], traj["z"]
    vx, vz = traj["vx"], traj["vz"]
    bed_mask = traj["type"][0] == 1
    vmax = max(float(np.max(np.hypot(vx[i], vz[i])[bed_mask])) for i in frames)
    rows = []
    for ax, i in zip(axes[:, 0], frames):
        speed = np.hypot(vx[i], vz[i])
        sel = bed_mask
        ax.quiver(
            x[i, sel],
            z[i, sel],
            vx[i, sel],
            vz[i, sel],
            speed[sel],
            cmap="viridis",
            clim=(0, vmax),
            angles="xy",
            scale_units="xy",
            scale=vmax / (1.2 * bed.d),
            width=0.0015,
        )
        ax.plot(x[i, ~bed_mask], z[i, ~bed_mask], "o", color="black", ms=4)
        ax.set_xlim(0, bed.container_width)
        ax.set_ylim(0, ztop)
        ax.set_aspect("equal")
        ax.set_yticks([])
        ax.text(0.005, 0.85, f"t = {times[i]:.2f} ms", transform=ax.transAxes, fontsize=8)
        rows.append(
            pd.DataFrame(
                {"t_ms": times[i], "id": traj["id"][i], "x_m": x[i], "z_m": z[i], "vx_mps": vx[i], "vz_mps": vz[i]}
            )
        )
    axes[-1, 0].set_xlabel("x [m]")
    fig.suptitle(
        f"Velocity vectors of the bed particles, {s['law']}, {s['bed']}, case {s['case']}, "
        f"{s['v_mps']:g} m/s (arrow length ∝ speed, max {vmax:.2f} m/s; thesis Fig 4.8)"
    )
    save_figure(fig, png, dpi=120, bbox_inches="tight")
    plt.close(fig)
    pd.concat(rows).to_csv(csv, index=False, float_format="%.6g")


def classify_regions(vz: np.ndarray, v_impact: float, moving_fraction: float) -> np.ndarray:
    """Thesis regions (3.2.2): 1 moving up (v_z > thr), 2 moving down (v_z < -thr), 3 not moving,
    with thr = moving_fraction * impact speed."""
    thr = moving_fraction * v_impact
    return np.where(vz > thr, 1, np.where(vz < -thr, 2, 3))


def regions_figure(settings, paths, png: Path, csv: Path):
    """Fig 4.12 (and the counterparts of Figs 3.14, 3.19): the bed 8 ms after impact, each particle
    coloured by region, and the count per region against speed and bed height."""
    frac = settings.cfg["figures"]["regions"]["moving_fraction"]
    runs = [_sequence(p) for p in paths]
    fig, axes = plt.subplots(
        len(runs), 1, figsize=(11, 2.3 * len(runs)), squeeze=False, sharex=True, layout="constrained"
    )
    rows = []
    ztop = max(settings.bed(s["bed"]).top_z + 8 * settings.bed(s["bed"]).d for s, _, _ in runs)
    for ax, (s, traj, times) in zip(axes[:, 0], runs):
        bed = settings.bed(s["bed"])
        i = len(times) - 1
        types = traj["type"][i]
        reg = classify_regions(traj["vz"][i], s["v_mps"], frac)
        patches, colours = [], []
        for xx, zz, rr, tt, g in zip(traj["x"][i], traj["z"][i], traj["radius"][i], types, reg):
            patches.append(Circle((xx, zz), rr))
            colours.append("black" if tt == 2 else REGION_COLOURS[g])
        ax.add_collection(PatchCollection(patches, facecolor=colours, edgecolor="k", linewidth=0.2))
        ax.set_xlim(0, bed.container_width)
        ax.set_ylim(0, ztop)
        ax.set_aspect("equal")
        ax.set_yticks([])
        bedmask = types == 1
        counts = {g: int(np.sum(reg[bedmask] == g)) for g in (1, 2, 3)}
        ax.set_title(
            f"{s['bed']}, {s['v_mps']:g} m/s, t = {times[i]:.1f} ms: up {counts[1]}, down {counts[2]}, "
            f"still {counts[3]}",
            fontsize=9,
        )
        rows.append(
            {
                "law": s["law"],
                "bed": s["bed"],
                "layers": bed.layers,
                "case": s["case"],
                "v_mps": s["v_mps"],
                "t_ms": times[i],
                "region1_up": counts[1],
                "region2_down": counts[2],
                "region3_still": counts[3],
                "threshold_mps": frac * s["v_mps"],
            }
        )
    handles = [Circle((0, 0), 1, color=REGION_COLOURS[g], label=REGION_NAMES[g]) for g in (1, 2, 3)]
    handles.append(Circle((0, 0), 1, color="black", label="incident particle"))
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=8)
    fig.suptitle(f"Regions 8 ms after impact (|v_z| > {frac:g} x impact speed counts as moving; thesis Fig 4.12)")
    save_figure(fig, png, dpi=120, bbox_inches="tight")
    plt.close(fig)
    pd.DataFrame(rows).to_csv(csv, index=False)


def bed3d_figure(settings, summary_path: Path, png: Path, panels: int = 4):
    """A three-dimensional bed and its impact, cut open through the impact point (PyVista, off
    screen): ``panels`` frames of the sequence, evenly spread, the bed coloured by its speed."""
    from .render import render_cutaway

    s, traj, times = _sequence(summary_path)
    bed = settings.bed(s["bed"])
    frames = sorted({int(round(k)) for k in np.linspace(0, len(times) - 1, min(panels, len(times)))})
    title = (
        f"{s['law']}, {s['bed']} ({bed.n_particles} particles), {s['incident']} at {s['v_mps']:g} m/s, "
        f"cut at y = {1e3 * s['start']['y_m']:.2f} mm through the impact point"
    )
    return render_cutaway(traj, frames, [times[f] for f in frames], png, bed.box(), s["start"]["y_m"], title)
