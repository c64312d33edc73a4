"""The fouling study's figures: the regime maps, the experiment's ranges beside the DEM's, the
sintered bed's classes (matplotlib) and a picture of a removal (PyVista, off screen). The numbers
they draw are :mod:`postprocess.fouling`'s (classification, regime tables, ranges)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .fouling import EXPERIMENT_POWDERY, EXPERIMENT_REMOVAL_ENERGY, EXPERIMENT_SINTERED, final_state
from .png import save_figure

COLOURS = {"stick": "#1f77b4", "bounce": "#2ca02c", "removal": "#d62728"}
BATCH_LABEL = {"b1": "29 um (batch 1)", "b2": "52 um (batch 2)", "b3": "75 um (batch 3)"}


def _save(fig, path: Path) -> Path:
    import matplotlib.pyplot as plt

    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return path


def _experiment_panel(ax, g: pd.DataFrame, ranges: dict, colours: dict, title: str) -> None:
    """The experiment's speed ranges (name -> (lowest, highest), None: open) as bars above a
    probability panel over the speeds of ``g``, and the panel's axes."""
    vmin, vmax = float(g["v_mps"].min()), float(g["v_mps"].max())
    for i, (name, (lo, hi)) in enumerate(ranges.items()):
        y = 1.08 + 0.07 * i
        ax.plot(
            [lo or vmin * 0.8, hi or vmax * 1.25],
            [y, y],
            color=colours[name],
            lw=5,
            alpha=0.6,
            solid_capstyle="butt",
            label=f"experiment {name}",
        )
    ax.set_xscale("log")
    ax.set_xlabel("impact speed [m/s]")
    ax.set_title(title, fontsize=9)
    ax.set_ylim(-0.03, 1.3)
    ax.grid(alpha=0.3)


def plot_regimes(reg: pd.DataFrame, path: Path, title: str = "") -> Path:
    """For each batch: the probability of stick, bounce and removal against the impact speed (95 %
    Wilson bands), with the experiment's ranges (3.1.3) as bars above."""
    return plot_regime_maps({"": reg}, path, title)


def _regime_panel(ax, g: pd.DataFrame, b: str, label: str = "") -> None:
    """One batch's probabilities of stick, bounce and removal against speed, with 95 % bands and the
    experiment's ranges above."""
    for name, c in COLOURS.items():
        ax.plot(
            g["v_mps"],
            g[f"p_{name}"],
            "o-",
            color=c,
            label=f"DEM {name}" + (" (without removal)" if name != "removal" else ""),
        )
        ax.fill_between(g["v_mps"], g[f"p_{name}_lo"], g[f"p_{name}_hi"], color=c, alpha=0.15, lw=0)
    if "n_bounce+removal" in g:  # the incident's bounce whatever it removes (the edges' bounce)
        p = (g["n_bounce"] + g["n_bounce+removal"]) / g["n"]
        ax.plot(g["v_mps"], p, "s--", color=COLOURS["bounce"], ms=4, label="DEM incident bounces (any removal)")
    head = f"{label}: " if label else ""
    _experiment_panel(
        ax,
        g,
        EXPERIMENT_POWDERY.get(b, {}),
        COLOURS,
        f"{head}{BATCH_LABEL.get(b, b)} on 29 um bed ({int(g['n'].iloc[0])} impacts a speed)",
    )


def plot_regime_maps(regs: dict, path: Path, title: str = "") -> Path:
    """The regime maps of several variants side by side (label -> regime table): a row per variant,
    a column per batch (:func:`plot_regimes` for one)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    batches = list(dict.fromkeys(b for reg in regs.values() for b in reg["batch"]))
    fig, axes = plt.subplots(
        len(regs), len(batches), figsize=(4.6 * len(batches), 4.2 * len(regs)), sharey=True, squeeze=False
    )
    for row, (label, reg) in zip(axes, regs.items()):
        for ax, b in zip(row, batches):
            g = reg[reg["batch"] == b].sort_values("v_mps")
            if len(g):
                _regime_panel(ax, g, b, label)
            else:
                ax.set_axis_off()
        row[0].set_ylabel("probability (bars: speeds seen in the experiment)")
    axes[0][-1].legend(fontsize=7, loc="center right")
    if title:
        fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def plot_overview(ranges: pd.DataFrame, path: Path) -> Path:
    """Fig 3.7d's counterpart: per batch and phenomenon, the speed range the experiment saw it in
    (light) and the range the DEM ensembles saw it in (dark)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    batches = list(dict.fromkeys(ranges["batch"]))
    fig, ax = plt.subplots(figsize=(7.5, 0.9 + 1.1 * len(batches)))
    ticks, labels = [], []
    lo_all = np.nanmin(pd.to_numeric(ranges[["dem_lowest_mps", "experiment_lowest_mps"]].stack(), errors="coerce"))
    hi_all = np.nanmax(pd.to_numeric(ranges[["dem_highest_mps", "experiment_highest_mps"]].stack(), errors="coerce"))
    for i, b in enumerate(batches):
        for j, name in enumerate(("stick", "bounce", "removal")):
            r = ranges[(ranges["batch"] == b) & (ranges["phenomenon"] == name)].iloc[0]
            y = i * 4 + j
            el, eh = r["experiment_lowest_mps"], r["experiment_highest_mps"]
            if el is not None or eh is not None:
                el = el if el is not None and not pd.isna(el) else lo_all * 0.7
                eh = eh if eh is not None and not pd.isna(eh) else hi_all * 1.4
                ax.plot([el, eh], [y + 0.15, y + 0.15], color=COLOURS[name], lw=6, alpha=0.35, solid_capstyle="butt")
            if r["dem_lowest_mps"] is not None and not pd.isna(r["dem_lowest_mps"]):
                ax.plot(
                    [r["dem_lowest_mps"], r["dem_highest_mps"]],
                    [y - 0.15, y - 0.15],
                    color=COLOURS[name],
                    lw=6,
                    solid_capstyle="butt",
                    marker="|",
                    ms=12,
                )
            ticks.append(y)
            labels.append(f"{BATCH_LABEL.get(b, b)}: {name}")
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("impact speed [m/s]")
    ax.set_title(
        "speeds at which each phenomenon was seen: experiment (light, thesis 3.1.3) and DEM (dark)", fontsize=9
    )
    ax.invert_yaxis()
    ax.grid(alpha=0.3, axis="x")
    return _save(fig, path)


# --- the sintered bed (thesis 3.1.4) ------------------------------------------------------------
SINTERED_COLOURS = {
    "bounce": "#2ca02c",
    "bounce+1 removed": "#ff7f0e",
    "bounce+2 or more removed": "#d62728",
    "stick": "#1f77b4",
    "removal": "#555555",
}
#: marker and line style of each class (two classes often have the same probability)
SINTERED_STYLES = {
    "bounce": "o-",
    "bounce+1 removed": "s--",
    "bounce+2 or more removed": "^:",
    "stick": "o-",
    "removal": "x-",
}


def plot_sintered(regs: dict, labels: dict, path: Path) -> Path:
    """One panel per variant (variant -> :func:`sintered_regimes` table, variant -> its label): the
    probability of each class against the impact speed, with 3.1.4's ranges as bars above."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(regs), figsize=(4.6 * len(regs), 4.2), sharey=True, squeeze=False)
    for ax, (name, reg) in zip(axes[0], regs.items()):
        g = reg.sort_values("v_mps")
        for cls, c in SINTERED_COLOURS.items():
            ax.plot(
                g["v_mps"],
                g[f"p_{cls}"],
                SINTERED_STYLES[cls],
                color=c,
                mfc="none" if "removed" in cls else c,
                ms=8 if cls == "bounce+1 removed" else 6,
                lw=0.8 if cls == "removal" else 1.5,
                label=f"DEM {cls}"
                + {"stick": " (whatever is removed)", "removal": " (whatever the incident does)"}.get(cls, ""),
            )
            ax.fill_between(g["v_mps"], g[f"p_{cls}_lo"], g[f"p_{cls}_hi"], color=c, alpha=0.15, lw=0)
        _experiment_panel(
            ax,
            g,
            EXPERIMENT_SINTERED,
            SINTERED_COLOURS,
            f"{labels.get(name, name)}\n52 um incidents, {int(g['n'].iloc[0])} impacts a speed",
        )
    axes[0][0].set_ylabel("probability (bars: speeds seen in the experiment, 3.1.4)")
    axes[0][-1].legend(fontsize=7, loc="center right")
    return _save(fig, path)


def plot_mechanisms(table: pd.DataFrame, path: Path) -> Path:
    """The mechanism study (:func:`postprocess.fouling.mechanisms` table): per batch and speed, the
    probability that the incident bounces (filled) and that bed particles are removed (open) for each
    entry, with 95 % intervals; each panel's title says whether the experiment saw bounce there."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = list(table.groupby(["batch", "v_mps"], sort=True))
    entries = list(dict.fromkeys(table["entry"]))
    labels = dict(zip(table["entry"], table["label"]))
    fig, axes = plt.subplots(1, len(groups), figsize=(2.6 * len(groups) + 3.2, 0.36 * len(entries) + 1.9), sharey=True)
    axes = np.atleast_1d(axes)
    y_of = {e: i for i, e in enumerate(entries)}
    for ax, ((b, v), g) in zip(axes, groups):
        for key, off, fill in (("bounce", -0.15, True), ("removal", 0.15, False)):
            c = COLOURS[key]
            y = np.array([y_of[e] for e in g["entry"]]) + off
            p = g[f"p_{key}"].to_numpy()
            err = np.vstack([p - g[f"p_{key}_lo"].to_numpy(), g[f"p_{key}_hi"].to_numpy() - p])
            ax.errorbar(
                p,
                y,
                xerr=err,
                fmt="o",
                color=c,
                mfc=c if fill else "none",
                ms=5,
                lw=1,
                capsize=2,
                label={"bounce": "incident bounces", "removal": "removal"}[key],
            )
        ax.set_xlim(-0.03, 1.03)
        seen = "bounce" if g["experiment_bounces_here"].all() else "no bounce"
        ax.set_title(f"{BATCH_LABEL.get(b, b)}\n{v:.3g} m/s (experiment: {seen})", fontsize=9)
        ax.set_xlabel("probability (95 % interval)")
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(range(len(entries)))
    axes[0].set_yticklabels([labels[e] for e in entries], fontsize=8)
    axes[0].invert_yaxis()
    axes[-1].legend(fontsize=7, loc="lower right")
    return _save(fig, path)


def plot_single_contact(summaries, path: Path) -> Path:
    """e(v) of the single contact (one panel per law and contact): the law integrated as an ODE (lines)
    and the engine's collisions (markers) for each batch, with the regime boundaries: the critical
    sticking velocity (engine, dashed; Thornton & Ning's closed form, a triangle) and the yield
    velocity (dotted)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    laws = list(dict.fromkeys(s["law"] for s in summaries))
    contacts = list(dict.fromkeys(s["contact"] for s in summaries))
    colours = {"b1": "#1f77b4", "b2": "#ff7f0e", "b3": "#2ca02c"}
    fig, axes = plt.subplots(len(laws), len(contacts), figsize=(5.2 * len(contacts), 3.6 * len(laws)), squeeze=False)
    for s in summaries:
        ax = axes[laws.index(s["law"])][contacts.index(s["contact"])]
        c = colours.get(s["batch"], "k")
        ode = sorted(s["ode"], key=lambda r: r["v_mps"])
        ax.plot(
            [r["v_mps"] for r in ode],
            [r["restitution"] for r in ode],
            "-",
            color=c,
            lw=1.2,
            label=f"{BATCH_LABEL.get(s['batch'], s['batch'])}: ODE",
        )
        runs = s["runs"]
        ax.plot(
            [r["v_mps"] for r in runs],
            [r["restitution"] or 0.0 for r in runs],
            "o",
            color=c,
            mfc="none",
            ms=4,
            label="engine",
        )
        if s["sticking_velocity_engine_mps"]:
            ax.axvline(s["sticking_velocity_engine_mps"], color=c, ls="--", lw=0.9)
        ax.axvline(s["yield_velocity_mps"], color=c, ls=":", lw=0.9)
        if s["sticking_velocity_closed_form_mps"]:
            ax.plot([s["sticking_velocity_closed_form_mps"]], [0.02], "^", color=c, ms=7)
    for i, law in enumerate(laws):
        for j, contact in enumerate(contacts):
            ax = axes[i][j]
            ax.set_xscale("log")
            ax.set_ylim(-0.03, 1.03)
            d = next((x["target_diameter_m"] for x in summaries if x["contact"] == contact), None)
            what = "the plate" if contact == "plate" else f"one bed particle ({1e6 * (d or 0):.0f} um)"
            ax.set_title(f"{law}: incident on {what}", fontsize=9)
            ax.set_xlabel("impact speed [m/s] (dashed: v_stick, engine; dotted: yield starts)")
            ax.set_ylabel("coefficient of restitution")
            ax.grid(alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    seen = dict(zip(labels, handles))
    axes[0][-1].legend(seen.values(), seen.keys(), fontsize=7, loc="lower right")
    return _save(fig, path)


def render_removal(run_dir: Path, removed_ids, path: Path, title: str = "") -> Path:
    """The final state of an impact that removed particles (PyVista, off screen): the bed's particles
    grey, the removed ones red, the incident dark; seen from the side, slightly above."""
    import pyvista as pv

    from .render import screenshot, spheres

    st = final_state(Path(run_dir))
    pos = np.column_stack([st["x"], st["y"], st["z"]])
    types = st["type"].astype(int)
    removed = np.isin(st["id"], removed_ids)
    pl = pv.Plotter(off_screen=True, window_size=(1200, 900))
    pl.set_background("white")
    for sel, colour in ((types == 1) & ~removed, "#c9c3b5"), (removed, "#c0392b"), (types == 2, "#2c3e50"):
        if sel.any():
            pl.add_mesh(spheres(pos[sel], st["radius"][sel]), color=colour, smooth_shading=True)
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    focus = np.array([0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.45 * hi[2]])
    span = float(hi[0] - lo[0])
    pl.camera_position = [tuple(focus + np.array([0.35 * span, -1.9 * span, 1.0 * span])), tuple(focus), (0, 0, 1)]
    pl.add_text(title, position="upper_left", font_size=11, color="black")
    return screenshot(pl, path)


def bounce_frames(vz: np.ndarray) -> list[int]:
    """The frames a bounce's picture shows, from the incident's vertical velocity in each frame: the
    first (its approach), its turn (the first frame moving up), its fastest rebound after the turn, and
    the last."""
    up = np.flatnonzero(vz >= 0.0)
    turn = int(up[0]) if len(up) else len(vz) // 2
    fastest = turn + int(np.argmax(vz[turn:]))
    return sorted({0, turn, fastest, len(vz) - 1})


def render_bounce(run_dir: Path, imp, summary: dict, path: Path) -> Path:
    """A bouncing impact cut open through the incident (PyVista, off screen): the bed by speed, the
    incident red, at the frames of :func:`bounce_frames`, from the run's full-bed frames; the periodic
    cell is drawn shifted (its images wrapped) so that the incident comes down over its middle."""
    from .dump import Trajectory, dump_file, read_dump
    from .render import render_cutaway

    traj = read_dump(dump_file(Path(run_dir), "dump.frames"))
    inc = int(np.flatnonzero(traj["type"][0] == 2)[0])
    xlo, xhi, ylo, yhi = imp.settling.bed.box()
    cols = dict(traj.columns)
    for c, lo, hi in (("x", xlo, xhi), ("y", ylo, yhi)):
        span = hi - lo
        cols[c] = lo + np.mod(traj[c] - traj[c][0, inc] + 0.5 * span, span)
    traj = Trajectory(steps=traj.steps, columns=cols)
    vz = traj["vz"][:, inc]
    frames = bounce_frames(vz)
    t = (traj.steps - traj.steps[0]) * imp.dt
    names = dict(zip(frames, ("approach", "turn", "fastest rebound", "end")))
    names[frames[-1]] = "end"
    labels = [f"{1e6 * t[f]:.2f} us: {names[f]}, incident v_z = {vz[f]:+.3f} m/s" for f in frames]
    ratio = summary.get("rebound_ratio")
    title = (
        f"{1e6 * imp.projectile.d:.0f} um at {imp.v:g} m/s: {summary['outcome']}"
        + (f", rebound ratio {ratio:.2f}" if ratio is not None else "")
        + f", {summary['removed']} removed"
    )
    y_inc = float(traj["y"][0, inc])
    box = (xlo, xhi, ylo, yhi)
    return render_cutaway(traj, frames, 1e3 * t[frames], path, box, y_inc, title=title, labels=labels)


# --- the located thresholds (postprocess/fouling_edges.py) ---------------------------------------
def plot_edges(table: pd.DataFrame, path: Path) -> Path:
    """Per variant and batch, the located edges (removal onset, the bounce window's two ends) with
    their brackets, beside the experiment's onset of removal (Table 3.1) and bounce range (Fig 3.7)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = list(dict.fromkeys(zip(table["variant"], table["batch"])))
    fig, ax = plt.subplots(figsize=(7.5, 1.0 + 0.9 * len(groups)))
    ticks, labels = [], []
    for i, (variant, b) in enumerate(groups):
        y = 2 * i
        lo, hi = EXPERIMENT_POWDERY.get(b, {}).get("bounce", (None, None))
        if lo and hi:
            ax.plot([lo, hi], [y + 0.3, y + 0.3], color=COLOURS["bounce"], lw=6, alpha=0.35, solid_capstyle="butt")
        onset = EXPERIMENT_REMOVAL_ENERGY.get(b, (None, None, None))[1]
        if onset:
            ax.plot([onset], [y + 0.3], "D", mfc="none", color=COLOURS["removal"], ms=8)
        g = table[(table["variant"] == variant) & (table["batch"] == b)]
        notes = []
        for r in g.itertuples():
            colour = COLOURS[r.phenomenon]
            if pd.notna(r.edge_mps):
                ax.errorbar(
                    [r.edge_mps],
                    [y - 0.3],
                    xerr=[[r.edge_mps - r.bracket_lo_mps], [r.bracket_hi_mps - r.edge_mps]],
                    fmt="D" if r.edge == "removal_onset" else ("<" if r.edge == "bounce_low" else ">"),
                    color=colour,
                    ms=7,
                    capsize=4,
                )
            else:
                notes.append(f"{r.edge}: {r.not_located}")
        if notes:
            ax.annotate("\n".join(notes), (0.01, y - 0.3), xycoords=("axes fraction", "data"), fontsize=6, va="center")
        ticks.append(y)
        labels.append(f"{variant}: {BATCH_LABEL.get(b, b)}")
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("impact speed [m/s]")
    ax.set_title(
        "located edges (dark, bracket as error bar): removal onset (D), bounce window (<, >);\n"
        "experiment (light): bounce range (Fig 3.7), onset of removal (open D, Table 3.1)",
        fontsize=8,
    )
    ax.invert_yaxis()
    ax.grid(alpha=0.3, axis="x")
    return _save(fig, path)


def plot_history_beds(table: pd.DataFrame, beds: dict, path: Path) -> Path:
    """The beds of the bed-history study beside the fresh one: the share of contacts that have yielded,
    the coordination number and the solid fraction against the consolidation stress (the fresh bed at
    the left edge), and the distribution of the contacts' largest past overlap over their elastic
    limit (the share of contacts above each ratio; :func:`postprocess.fouling.contact_history`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_y, ax_c, ax_d) = plt.subplots(1, 3, figsize=(13.5, 4.0), layout="constrained")
    pressed = table[table["consolidation_stress_Pa"] > 0].sort_values("consolidation_stress_Pa")
    fresh = table[table["consolidation_stress_Pa"] == 0]
    for ax, key, name in (
        (ax_y, "yielded_share", "share of contacts yielded"),
        (ax_c, "coordination_number", "coordination number"),
    ):
        ax.plot(pressed["consolidation_stress_Pa"], pressed[key], "o-", color="k", label="pressed")
        if len(fresh) and len(pressed):
            ax.axhline(float(fresh[key].iloc[0]), color="tab:blue", ls="--", label="fresh")
        ax.set_xscale("log")
        ax.set_xlabel("consolidation stress [Pa]")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    ax_s = ax_c.twinx()
    ax_s.plot(pressed["consolidation_stress_Pa"], pressed["solid_fraction"], "s:", color="tab:green", ms=4)
    ax_s.set_ylabel("bulk solid fraction (squares)", color="tab:green")
    mid = float(pd.to_numeric(table["solid_fraction"], errors="coerce").mean())
    if len(pressed) and np.isfinite(mid):  # +-0.02 about the beds' mean: a change of the 4th digit reads as none
        ax_s.set_ylim(mid - 0.02, mid + 0.02)
    ax_y.legend(fontsize=8)
    cmap = plt.get_cmap("viridis")
    order = list(fresh["entry"]) + list(pressed["entry"])
    for i, name in enumerate(order):
        h = (beds[name].get("history") or {}).get("histogram")
        if not h:
            continue
        edges = np.array([e if e is not None else np.inf for e in h["edges"]])
        counts = np.array(h["counts"], dtype=float)
        above = 1.0 - np.cumsum(counts) / max(counts.sum(), 1.0)  # share above each upper edge
        x, y = edges[1:-1], above[:-1]
        colour = "tab:blue" if name in set(fresh["entry"]) else cmap(i / max(len(order) - 1, 1))
        label = table.set_index("entry").loc[name, "label"]
        ax_d.step(x, y, where="post", color=colour, label=label)
    ax_d.axvline(1.0, color="grey", ls=":", lw=0.8)
    ax_d.set_xscale("log")
    ax_d.set_xlabel("largest past overlap / elastic limit")
    ax_d.set_ylabel("share of contacts above")
    ax_d.legend(fontsize=6)
    ax_d.grid(alpha=0.3)
    fig.suptitle("Fouling beds with a history: pressed under a lid and released, beside the fresh bed", fontsize=10)
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return Path(path)


def _geometric_edges(values) -> np.ndarray:
    """Cell edges for a log axis through ``values`` (geometric midpoints, the ends mirrored)."""
    v = np.log(np.sort(np.asarray(values, dtype=float)))
    if len(v) == 1:
        return np.exp(np.array([v[0] - 0.35, v[0] + 0.35]))
    mid = (v[1:] + v[:-1]) / 2
    return np.exp(np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]]))


def _plane_panel(ax, g: pd.DataFrame, gx: list, gy: list, level: float):
    """One observation of one batch over the plane: the probability in each cell, its count, and the
    curve where it equals ``level`` (interpolated between the grid's points)."""
    p = g.pivot(index="stress_Pa", columns="gamma_factor", values="p").reindex(index=gy, columns=gx)
    n = g.pivot(index="stress_Pa", columns="gamma_factor", values="n").reindex(index=gy, columns=gx)
    mesh = ax.pcolormesh(_geometric_edges(gx), _geometric_edges(gy), p.values, cmap="magma", vmin=0, vmax=1)
    for (y, x), val in np.ndenumerate(p.values):
        if np.isfinite(val):
            k = int(round(val * n.values[y, x]))
            colour = "w" if val < 0.6 else "k"
            ax.text(gx[x], gy[y], f"{k}/{int(n.values[y, x])}", ha="center", va="center", fontsize=7, color=colour)
    if len(gx) > 1 and len(gy) > 1 and np.isfinite(p.values).all():
        ax.contour(gx, gy, p.values, levels=[level], colors="c", linewidths=1.5)
    _plane_axes(ax, gx, gy)
    return mesh


def _plane_axes(ax, gx: list, gy: list) -> None:
    """Log axes ticked at the plane's grid values only (factor; stress in kPa or MPa)."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(gx, [f"{g:g}" for g in gx])
    ax.set_yticks(gy, [f"{s / 1e6:g} MPa" if s >= 1e6 else f"{s / 1e3:g} kPa" for s in gy])
    ax.minorticks_off()


def _plane_overlay(ax, colours: dict, styles: dict, gx: list, gy: list, level: float) -> None:
    """The plane's overlay panel: the legend of its curves (colour: batch; line: observation), the
    grid's points, and its axes."""
    for b, colour in colours.items():
        ax.plot([], [], color=colour, label=b)
    for o, style in styles.items():
        ax.plot([], [], color="k", ls=style, label=o.replace("_", " "))
    gxx, gyy = np.meshgrid(gx, gy)
    ax.plot(gxx.ravel(), gyy.ravel(), "k.", ms=4)
    _plane_axes(ax, gx, gy)
    ex, ey = _geometric_edges(gx), _geometric_edges(gy)
    ax.set_xlim(ex[0], ex[-1])
    ax.set_ylim(ey[0], ey[-1])
    ax.set_xlabel("surface energy / configured")
    ax.set_ylabel("consolidation stress [Pa]")
    ax.set_title(f"where each observation is met (probability {level:g})", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def plot_plane(table: pd.DataFrame, level: float, path: Path) -> Path:
    """The calibration plane (:func:`postprocess.fouling.plane_table`): for each batch (rows) and
    observation of the experiment (columns), the phenomenon's probability at the observed speed over
    the surface energy factor and the consolidation stress, each cell with its count, and the curve
    where it equals ``level`` (where the map meets the observation); the right-hand panel draws the
    curves of all of them in one plane (colour: batch; line: observation)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from postprocess.fouling import OBSERVATIONS

    batches = list(dict.fromkeys(table["batch"]))
    obs = list(OBSERVATIONS)
    fig = plt.figure(figsize=(15.0, 3.3 * len(batches) + 0.6), layout="constrained")
    grid = fig.add_gridspec(len(batches), len(obs) + 2)
    ax_all = fig.add_subplot(grid[:, len(obs) :])
    colours = dict(zip(batches, ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"), strict=False))
    styles = dict(zip(obs, ("-", ":", "--"), strict=False))
    gx, gy = sorted(set(table["gamma_factor"])), sorted(set(table["stress_Pa"]))
    mesh, panels = None, []
    for i, b in enumerate(batches):
        for j, o in enumerate(obs):
            ax = fig.add_subplot(grid[i, j])
            panels.append(ax)
            g = table[(table["batch"] == b) & (table["observation"] == o)]
            mesh = _plane_panel(ax, g, gx, gy, level)
            if len(gx) > 1 and len(gy) > 1 and g["p"].notna().all() and len(g) == len(gx) * len(gy):
                p = g.pivot(index="stress_Pa", columns="gamma_factor", values="p").reindex(index=gy, columns=gx)
                ax_all.contour(gx, gy, p.values, levels=[level], colors=[colours[b]], linestyles=styles[o])
            v = float(g["v_mps"].iloc[0]) if len(g) else float("nan")
            ax.set_title(f"{b}: {o.replace('_', ' ')} ({v:g} m/s)", fontsize=9)
            if i == len(batches) - 1:
                ax.set_xlabel("surface energy / configured")
            if j == 0:
                ax.set_ylabel("consolidation stress [Pa]")
    if mesh is not None:
        fig.colorbar(
            mesh,
            ax=panels,
            shrink=0.6,
            label="probability at the experiment's speed",
        )
    _plane_overlay(ax_all, colours, styles, gx, gy, level)
    fig.suptitle(
        "The calibration plane: surface energy x consolidation stress against the experiment's onsets (thesis 3.1.3)",
        fontsize=10,
    )
    save_figure(fig, path, dpi=120)
    plt.close(fig)
    return Path(path)


# long: three panels of one kernel, each batch drawn with its points, intervals and fitted form
def plot_kernel(table: pd.DataFrame, fits: dict, path: Path) -> Path:
    """The deposition kernel of one map (:mod:`postprocess.kernel`): P(stick) against the speed per
    batch with its Wilson intervals and, where the map holds a transition, the fitted logistic; the
    removed mass per impact against the incident's kinetic energy with its bootstrap intervals and the
    fitted power law; and the net deposited share of the incident's mass against the speed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy.special import expit

    fig, (ax_p, ax_m, ax_n) = plt.subplots(1, 3, figsize=(14.0, 4.2), layout="constrained")
    for i, (b, g) in enumerate(table.groupby("batch")):
        colour = f"C{i}"
        label = f"{b} ({1e6 * g['mean_diameter_m'].mean():.0f} um)"
        ax_p.errorbar(
            g["v_mps"],
            g["p_stick"],
            yerr=[g["p_stick"] - g["p_stick_lo"], g["p_stick_hi"] - g["p_stick"]],
            fmt="o",
            color=colour,
            ms=4,
            capsize=2,
            label=label,
        )
        f = fits["batches"].get(b, {})
        if f.get("sticking") and not f["sticking"].get("at_bound"):
            v = np.geomspace(g["v_mps"].min(), g["v_mps"].max(), 200)
            s = f["sticking"]
            ax_p.plot(v, expit(-(np.log(v) - np.log(s["v_c_mps"])) / s["width_ln_v"]), color=colour)
        hit = g[g["mean_removed_mass_kg"] > 0]
        ax_m.errorbar(
            hit["mean_kinetic_energy_J"],
            hit["mean_removed_mass_kg"],
            yerr=[
                hit["mean_removed_mass_kg"] - hit["mean_removed_mass_lo_kg"],
                hit["mean_removed_mass_hi_kg"] - hit["mean_removed_mass_kg"],
            ],
            fmt="o",
            color=colour,
            ms=4,
            capsize=2,
            label=label,
        )
        if f.get("removal"):
            r = f["removal"]
            e = np.geomspace(r["onset_energy_J"] * 1.01, g["mean_kinetic_energy_J"].max(), 200)
            ax_m.plot(e, r["prefactor_kg"] * (e - r["onset_energy_J"]) ** r["exponent"], color=colour)
        ax_n.plot(g["v_mps"], g["net_deposited_fraction"], "o-", color=colour, ms=4, label=label)
        lo = g["mean_net_deposited_mass_lo_kg"] / g["mean_incident_mass_kg"]
        hi = g["mean_net_deposited_mass_hi_kg"] / g["mean_incident_mass_kg"]
        ax_n.fill_between(g["v_mps"], lo, hi, color=colour, alpha=0.2)
    for ax in (ax_p, ax_m, ax_n):
        ax.set_xscale("log")
        ax.grid(alpha=0.3)
    ax_p.set(xlabel="impact speed [m/s]", ylabel="P(stick): the incident stays", ylim=(-0.05, 1.05))
    ax_m.set(xlabel="incident kinetic energy [J]", ylabel="removed mass per impact [kg]", yscale="log")
    ax_n.axhline(0.0, color="grey", lw=0.8)
    ax_n.set(xlabel="impact speed [m/s]", ylabel="net deposited mass / incident mass")
    ax_p.legend(fontsize=7)
    c = fits.get("collapse") or {}
    note = (
        "no sticking transition in the map"
        if not c.get("pooled")
        else (
            f"collapse in E_k/(gamma d^2): pooled x_c {c['pooled']['x_c']:.3g}, likelihood ratio "
            f"{c.get('likelihood_ratio', float('nan')):.1f} on {c.get('degrees_of_freedom', 0)} d.o.f."
        )
    )
    ax_p.set_title(note, fontsize=8)
    fig.suptitle("Deposition kernel: what stays and what leaves per impact", fontsize=10)
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return Path(path)


def plot_flows(sweep: pd.DataFrame, bands: dict, path: Path) -> Path:
    """Net deposited share of the arriving mass against the flow's mean impact speed, one curve per
    batch (its sizes; the speeds log-normal about the mean), with the kernel's 95 % interval, and the
    experiment's bounce window (shaded) and removal onset (dashed) of each batch (thesis 3.1.3)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 4.5), layout="constrained")
    for i, (b, g) in enumerate(sweep.groupby("batch")):
        colour = f"C{i}"
        ax.plot(g["mean_speed_mps"], g["net_deposited_fraction"], color=colour, label=b)
        ax.fill_between(
            g["mean_speed_mps"], g["net_deposited_fraction_lo"], g["net_deposited_fraction_hi"], color=colour, alpha=0.2
        )
        band = bands.get(b, {})
        lo, hi = band.get("bounce", (None, None))
        if lo and hi:
            ax.axvspan(lo, hi, ymin=0.02 + 0.03 * i, ymax=0.05 + 0.03 * i, color=colour, alpha=0.6)
        onset = band.get("removal", (None, None))[0]
        if onset:
            ax.axvline(onset, color=colour, ls="--", lw=1)
    ax.axhline(0.0, color="grey", lw=0.8)
    ax.set_xscale("log")
    ax.set(xlabel="mean impact speed of the flow [m/s]", ylabel="net deposited mass / arriving mass")
    ax.set_title("bars: the experiment's bounce windows; dashed: its removal onsets", fontsize=8)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return Path(path)
