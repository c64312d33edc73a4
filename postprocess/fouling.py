"""The fouling study's analysis: each impact classified, the ensembles as regime maps (thesis 3.1.3).

Classification of one impact (:func:`classify`), from the run's final state (``dump.final``: every
atom's position, radius and velocity at the end of the run, which ends ``t_free`` after the
incident's last contact or at ``t_max``):

- Two bodies touch when their surfaces overlap (centre distance < r_i + r_j, periodic images in x
  and y), exactly where the thesis law's forces act (adhesion too acts only in contact, eq 4.17);
  a particle touches the bottom plate when z < r. In a sintered bed a stretched neck holds on a
  little past touching: there the distance is (r_i + r_j)(1 + reach), reach twice a neck's
  stretch at breaking (``Study.classify_reach``). The contacts split the atoms into clusters.
- The bed is every cluster that touches the plate. A cluster that does not has left the bed if
  its centre of mass moves up fast enough to rise ``rise`` mean bed diameters (v_z^2 / 2g >= rise
  d): out of contact no force but gravity acts on it, so its flight is known; a slower one falls
  back (it is counted as ``loosened``, not removed).
- The incident **sticks** when it ends in the bed or in a cluster that falls back, and **bounces**
  when its cluster leaves. **Removal**: the bed particles in leaving clusters (those carried off by
  the incident included), counted. The thesis's classes: stick, bounce (without removal) and
  removal (whatever the incident does); the combinations stick+removal and bounce+removal are kept.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from .dump import dump_file, read_dump
from .summary import from_record, write_json

#: the thesis's regimes for the powdery bed (3.1.3, Figs 3.7, 3.8): incident batch ->
#: outcome -> (lowest, highest) speed [m/s] at which it was seen (None: open)
EXPERIMENT_POWDERY = {
    "b1": {"stick": (None, 0.41), "bounce": (0.15, 2.1), "removal": (1.45, None)},
    "b2": {"stick": (None, 0.58), "bounce": (0.44, 0.96), "removal": (0.53, None)},
    "b3": {"stick": (None, 0.34), "bounce": (0.25, 0.91), "removal": (0.33, None)},
}
#: Table 3.1: batch -> (incident diameter [um], speed at the onset of removal [m/s], kinetic energy [J])
EXPERIMENT_REMOVAL_ENERGY = {"b1": (29, 1.45, 1.2028e-10), "b2": (52, 0.53, 0.9265e-10), "b3": (75, 0.33, 1.2595e-10)}
#: the sintered bed (3.1.4, Fig 3.11): outcome -> speed range [m/s]
EXPERIMENT_SINTERED = {"bounce": (0.26, 2.50), "bounce+1 removed": (0.39, 4.02),
                       "bounce+2 or more removed": (0.91, None)}
OUTCOMES = ("stick", "bounce", "stick+removal", "bounce+removal")


def _clusters(pos: np.ndarray, radius: np.ndarray, period: tuple, reach: float = 0.0) -> tuple[int, np.ndarray, int]:
    """(number of clusters, cluster of each atom, contacts) of the spheres at ``pos`` (n, 3) with
    ``radius``; ``period``: periodic cell lengths in x and y (None: not periodic). Two spheres touch
    when their centres are closer than (r_i + r_j)(1 + ``reach``)."""
    n = len(radius)
    # cKDTree's periodic box: the cell's period where it has one, else a length no pair can span
    span = 10.0 * float(np.ptp(pos, axis=0).max() + 4 * radius.max())
    boxsize = [period[0] or span, period[1] or span, span]
    p = np.mod(pos - pos.min(axis=0), boxsize)
    tree = cKDTree(p, boxsize=boxsize)
    pairs = tree.query_pairs(2.0 * radius.max(), output_type="ndarray")
    if len(pairs):
        d = p[pairs[:, 0]] - p[pairs[:, 1]]
        for ax in (0, 1):
            d[:, ax] -= boxsize[ax] * np.round(d[:, ax] / boxsize[ax])
        touch = np.linalg.norm(d, axis=1) < (radius[pairs[:, 0]] + radius[pairs[:, 1]]) * (1.0 + reach)
        pairs = pairs[touch]
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n)) if len(pairs) else \
        coo_matrix((n, n))
    k, labels = connected_components(graph, directed=False)
    return k, labels, int(len(pairs))


def classify(final: dict, period: tuple, gravity: float, rise_height: float, incident_type: int = 2,
             bed_type: int = 1, reach: float = 0.0) -> dict:
    """Classify one impact's final state (module doc). ``final``: arrays id, type, mass, radius,
    x, y, z, vx, vy, vz of every atom; ``rise_height`` [m]: how high a detached cluster must be able
    to rise to have left; ``reach``: contacts reach this fraction of r_i + r_j past touching (a
    sintered bed's stretched necks)."""
    pos = np.column_stack([final["x"], final["y"], final["z"]])
    r = np.asarray(final["radius"], dtype=float)
    m = np.asarray(final["mass"], dtype=float)
    vz = np.asarray(final["vz"], dtype=float)
    types = np.asarray(final["type"]).astype(int)
    k, labels, n_contacts = _clusters(pos, r, period, reach)
    grounded = np.zeros(k, dtype=bool)
    grounded[np.unique(labels[pos[:, 2] < r])] = True
    mass = np.bincount(labels, weights=m, minlength=k)
    vz_com = np.bincount(labels, weights=m * vz, minlength=k) / mass
    rises = np.where(vz_com > 0, vz_com ** 2 / (2.0 * gravity) if gravity > 0 else np.inf, -np.inf)
    leaves = ~grounded & (rises >= rise_height)
    inc = np.flatnonzero(types == incident_type)
    if len(inc) != 1:
        raise ValueError(f"the final state holds {len(inc)} incident particles (atom type {incident_type}), not one")
    ci = labels[inc[0]]
    bed = types == bed_type
    removed = bed & leaves[labels]
    loosened = bed & ~grounded[labels] & ~leaves[labels]
    incident = "bounce" if leaves[ci] else "stick"
    outcome = incident + ("+removal" if removed.any() else "")
    return {
        "outcome": outcome, "incident": incident, "removed": int(removed.sum()),
        "removed_ids": [int(i) for i in np.asarray(final["id"])[removed]],
        "carried_by_incident": int((bed & (labels == ci)).sum()) if leaves[ci] else 0,
        "loosened": int(loosened.sum()),
        "incident_in_bed": bool(grounded[ci]),
        "incident_vz_mps": float(vz[inc[0]]),
        "incident_rise_m": float(rises[ci]) if math.isfinite(rises[ci]) else None,
        "clusters": int(k), "contacts": n_contacts,
    }


def bulk_solid_fraction(z: np.ndarray, r: np.ndarray, area: float, skip: float) -> float:
    """The solid fraction of a bed of spheres (centre heights ``z``, radii ``r``) over a floor of
    ``area``, in the slab from ``skip`` above the floor to ``skip`` below its highest sphere top (the
    bulk, without the ordered layer on the plate and the ragged surface): the spheres' exact volume
    in the slab over the slab's."""
    a, b = skip, float(np.max(z + r)) - skip
    if not b > a:
        return math.nan
    u1, u2 = np.clip(a - z, -r, r), np.clip(b - z, -r, r)
    vol = np.pi * ((r ** 2 * u2 - u2 ** 3 / 3) - (r ** 2 * u1 - u1 ** 3 / 3))
    return float(vol.sum() / (area * (b - a)))


def add_connectivity(summary_path: Path, period: tuple, d: float | None = None) -> dict:
    """Add to a settled bed's summary how connected it is: the fraction of its particles in the
    clusters that touch the plate (``connected_fraction``; a bed whose contacts opened while it was
    prepared has particles lying loose, and its impacts say little) and the number of clusters; and
    with the mean diameter ``d`` its porosity: the bulk solid fraction (:func:`bulk_solid_fraction`,
    2 d from the plate and the top) and the coordination number (2 contacts / particles)."""
    summary_path = Path(summary_path)
    s = json.loads(summary_path.read_text())
    tr = read_dump(dump_file(summary_path.parent / "run", "dump.settled"))
    st = {c: tr[c][0] for c in ("type", "radius", "x", "y", "z")}
    bed = st["type"] == 1
    pos = np.column_stack([st["x"], st["y"], st["z"]])[bed]
    k, labels, _ = _clusters(pos, st["radius"][bed], period)
    grounded = np.unique(labels[pos[:, 2] < st["radius"][bed]])
    s["connected_fraction"] = float(np.isin(labels, grounded).mean())
    s["clusters"] = int(k)
    if d is not None and period[0] and period[1]:
        s["solid_fraction"] = bulk_solid_fraction(pos[:, 2], st["radius"][bed], period[0] * period[1], 2.0 * d)
        s["coordination_number"] = 2.0 * s["contacts"] / int(bed.sum())
    write_json(summary_path, s)
    return s


def final_state(run_dir: Path) -> dict:
    """The last frame of ``dump.final`` as a dict of 1-D arrays, and its time step (``step``)."""
    tr = read_dump(dump_file(run_dir, "dump.final"))
    out = {c: tr[c][-1] for c in ("id", "type", "mass", "radius", "x", "y", "z", "vx", "vy", "vz")}
    out["step"] = int(tr.steps[-1])
    return out


def summarise(imp, run_dir: Path, rise: float, dest: Path | None = None, reach: float = 0.0) -> dict:
    """Classify the impact ``imp`` (:class:`liggghts_inputs.fouling.FoulingImpact`) run in
    ``run_dir`` and write ``summary.json`` beside it (default ``dest``: its parent); ``reach``: as
    :func:`classify`'s (:attr:`liggghts_inputs.fouling.Study.classify_reach`)."""
    run_dir = Path(run_dir)
    dest = Path(dest) if dest is not None else run_dir.parent
    record = json.loads((run_dir / "run.json").read_text())
    s = imp.settling
    d_bed = s.bed.d
    final = final_state(run_dir)
    out = classify(final, s.bed.period(), s.gravity, rise * d_bed, reach=reach)
    bed = final["type"] == 1
    ke_bed = float(0.5 * np.sum(final["mass"][bed] * (final["vx"][bed] ** 2 + final["vy"][bed] ** 2
                                                      + final["vz"][bed] ** 2)))
    inc = imp.projectile
    ke_in = 0.5 * inc.mass * imp.v ** 2
    summary = {
        "batch": imp.batch, "member": imp.member, "v_mps": imp.v, "incident_diameter_m": inc.d,
        "incident_mass_kg": inc.mass, "incident_kinetic_energy_J": ke_in,
        **out,
        "rebound_ratio": (out["incident_vz_mps"] / imp.v) if out["incident"] == "bounce" else None,
        "bed_kinetic_energy_end_J": ke_bed,
        "first_touch": record.get("first_touch"),
        "t_end_s": final["step"] * imp.dt, "dt_s": imp.dt, "steps": final["step"],
        "classification": {"rise_bed_diameters": rise, "rise_height_m": rise * d_bed, "contact_reach": reach,
                           "definition": __doc__.split("Classification of one impact", 1)[1].split("\n\n")[0]},
    }
    write_json(dest / "summary.json", from_record(summary, record, run_dir))
    return summary


# --- ensembles --------------------------------------------------------------------------------
def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion k / n."""
    if n == 0:
        return (math.nan, math.nan)
    p = k / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, c - h), min(1.0, c + h))


def collect(paths) -> pd.DataFrame:
    """One row per impact summary."""
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        rows.append({k: s[k] for k in ("batch", "member", "v_mps", "incident_diameter_m", "incident_kinetic_energy_J",
                                        "outcome", "incident", "removed", "loosened", "rebound_ratio",
                                        "bed_kinetic_energy_end_J", "t_end_s")})
    return pd.DataFrame(rows).sort_values(["batch", "v_mps", "member"]).reset_index(drop=True)


def regimes(df: pd.DataFrame) -> pd.DataFrame:
    """Per batch and speed: counts and probabilities of stick, bounce and removal (the thesis's three
    phenomena; removal whatever the incident does) and of the four outcomes, with 95 % intervals."""
    rows = []
    for (b, v), g in df.groupby(["batch", "v_mps"]):
        n = len(g)
        row = {"batch": b, "v_mps": v, "n": n, "mean_diameter_um": 1e6 * g["incident_diameter_m"].mean(),
               "mean_removed": g["removed"].mean(), "max_removed": int(g["removed"].max())}
        phen = {"stick": g["incident"].eq("stick") & g["removed"].eq(0),
                "bounce": g["incident"].eq("bounce") & g["removed"].eq(0),
                "removal": g["removed"].gt(0)}
        for name, sel in phen.items():
            k = int(sel.sum())
            lo, hi = wilson(k, n)
            row.update({f"p_{name}": k / n, f"p_{name}_lo": lo, f"p_{name}_hi": hi})
        for o in OUTCOMES:
            row[f"n_{o}"] = int(g["outcome"].eq(o).sum())
        rows.append(row)
    return pd.DataFrame(rows)


def observed_ranges(reg: pd.DataFrame) -> pd.DataFrame:
    """Per batch and phenomenon: the lowest and highest speed at which the ensembles saw it (the
    experiment's way of stating its regimes), beside the experiment's."""
    rows = []
    for b, g in reg.groupby("batch"):
        for name in ("stick", "bounce", "removal"):
            seen = g.loc[g[f"p_{name}"] > 0, "v_mps"]
            exp = EXPERIMENT_POWDERY.get(b, {}).get(name, (None, None))
            rows.append({"batch": b, "phenomenon": name,
                         "dem_lowest_mps": float(seen.min()) if len(seen) else None,
                         "dem_highest_mps": float(seen.max()) if len(seen) else None,
                         "experiment_lowest_mps": exp[0], "experiment_highest_mps": exp[1]})
    return pd.DataFrame(rows)


def removal_onset(df: pd.DataFrame) -> pd.DataFrame:
    """Table 3.1's counterpart: per batch the lowest speed whose ensemble removed a particle, the
    mean incident kinetic energy of the removing impacts there, and the experiment's."""
    rows = []
    for b, g in df.groupby("batch"):
        rem = g[g["removed"] > 0]
        exp = EXPERIMENT_REMOVAL_ENERGY.get(b, (None, None, None))
        if len(rem):
            v0 = float(rem["v_mps"].min())
            ke = float(rem.loc[rem["v_mps"] == v0, "incident_kinetic_energy_J"].mean())
        else:
            v0, ke = None, None
        rows.append({"batch": b, "mean_diameter_um": 1e6 * g["incident_diameter_m"].mean(),
                     "dem_onset_speed_mps": v0, "dem_kinetic_energy_J": ke,
                     "experiment_diameter_um": exp[0], "experiment_onset_speed_mps": exp[1],
                     "experiment_kinetic_energy_J": exp[2]})
    return pd.DataFrame(rows)


# --- figures ------------------------------------------------------------------------------------
COLOURS = {"stick": "#1f77b4", "bounce": "#2ca02c", "removal": "#d62728"}
BATCH_LABEL = {"b1": "29 um (batch 1)", "b2": "52 um (batch 2)", "b3": "75 um (batch 3)"}


def _save(fig, path: Path) -> Path:
    import matplotlib.pyplot as plt
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def _experiment_panel(ax, g: pd.DataFrame, ranges: dict, colours: dict, title: str) -> None:
    """The experiment's speed ranges (name -> (lowest, highest), None: open) as bars above a
    probability panel over the speeds of ``g``, and the panel's axes."""
    vmin, vmax = float(g["v_mps"].min()), float(g["v_mps"].max())
    for i, (name, (lo, hi)) in enumerate(ranges.items()):
        y = 1.08 + 0.07 * i
        ax.plot([lo or vmin * 0.8, hi or vmax * 1.25], [y, y], color=colours[name], lw=5, alpha=0.6,
                solid_capstyle="butt", label=f"experiment {name}")
    ax.set_xscale("log")
    ax.set_xlabel("impact speed [m/s]")
    ax.set_title(title, fontsize=9)
    ax.set_ylim(-0.03, 1.3)
    ax.grid(alpha=0.3)


def plot_regimes(reg: pd.DataFrame, path: Path, title: str = "") -> Path:
    """For each batch: the probability of stick, bounce and removal against the impact speed (95 %
    Wilson bands), with the experiment's ranges (3.1.3) as bars above."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    batches = list(dict.fromkeys(reg["batch"]))
    fig, axes = plt.subplots(1, len(batches), figsize=(4.6 * len(batches), 4.2), sharey=True, squeeze=False)
    for ax, b in zip(axes[0], batches):
        g = reg[reg["batch"] == b].sort_values("v_mps")
        for name, c in COLOURS.items():
            ax.plot(g["v_mps"], g[f"p_{name}"], "o-", color=c,
                    label=f"DEM {name}" + (" (without removal)" if name != "removal" else ""))
            ax.fill_between(g["v_mps"], g[f"p_{name}_lo"], g[f"p_{name}_hi"], color=c, alpha=0.15, lw=0)
        _experiment_panel(ax, g, EXPERIMENT_POWDERY.get(b, {}), COLOURS,
                          f"{BATCH_LABEL.get(b, b)} on 29 um bed ({int(g['n'].iloc[0])} impacts a speed)")
    axes[0][0].set_ylabel("probability (bars: speeds seen in the experiment)")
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
                ax.plot([r["dem_lowest_mps"], r["dem_highest_mps"]], [y - 0.15, y - 0.15], color=COLOURS[name],
                        lw=6, solid_capstyle="butt", marker="|", ms=12)
            ticks.append(y)
            labels.append(f"{BATCH_LABEL.get(b, b)}: {name}")
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("impact speed [m/s]")
    ax.set_title("speeds at which each phenomenon was seen: experiment (light, thesis 3.1.3) and DEM (dark)",
                 fontsize=9)
    ax.invert_yaxis()
    ax.grid(alpha=0.3, axis="x")
    return _save(fig, path)


# --- the sintered bed (thesis 3.1.4) ------------------------------------------------------------
#: the sintered bed's classes (Fig 3.11): the incident bounces and removes none, one, or two or more
SINTERED_CLASSES = {"bounce": (0, 0), "bounce+1 removed": (1, 1), "bounce+2 or more removed": (2, None)}
SINTERED_COLOURS = {"bounce": "#2ca02c", "bounce+1 removed": "#ff7f0e", "bounce+2 or more removed": "#d62728",
                    "stick": "#1f77b4", "removal": "#555555"}
#: marker and line style of each class (two classes often have the same probability)
SINTERED_STYLES = {"bounce": "o-", "bounce+1 removed": "s--", "bounce+2 or more removed": "^:", "stick": "o-",
                   "removal": "x-"}


def sintered_regimes(df: pd.DataFrame) -> pd.DataFrame:
    """Per speed: the probabilities of Fig 3.11's classes (the incident bounces and removes 0, 1, or 2
    or more bed particles), of a stick (whatever is removed, a class the experiment never saw) and
    of removal (whatever the incident does), with 95 % Wilson intervals."""
    rows = []
    for v, g in df.groupby("v_mps"):
        n = len(g)
        row = {"v_mps": v, "n": n, "mean_removed": g["removed"].mean(), "max_removed": int(g["removed"].max())}
        bounce = g["incident"].eq("bounce")
        sel = {name: bounce & g["removed"].ge(lo) & (g["removed"].le(hi) if hi is not None else True)
               for name, (lo, hi) in SINTERED_CLASSES.items()}
        sel["stick"] = g["incident"].eq("stick")
        sel["removal"] = g["removed"].gt(0)
        for name, m in sel.items():
            k = int(m.sum())
            lo, hi = wilson(k, n)
            row.update({f"p_{name}": k / n, f"p_{name}_lo": lo, f"p_{name}_hi": hi})
        rows.append(row)
    return pd.DataFrame(rows)


def sintered_ranges(reg: pd.DataFrame) -> pd.DataFrame:
    """Per class: the lowest and highest speed at which the ensembles saw it, beside 3.1.4's."""
    rows = []
    for name in (*SINTERED_CLASSES, "stick", "removal"):
        seen = reg.loc[reg[f"p_{name}"] > 0, "v_mps"]
        exp = EXPERIMENT_SINTERED.get(name, (None, None))
        rows.append({"class": name, "dem_lowest_mps": float(seen.min()) if len(seen) else None,
                     "dem_highest_mps": float(seen.max()) if len(seen) else None,
                     "experiment_lowest_mps": exp[0], "experiment_highest_mps": exp[1]})
    return pd.DataFrame(rows)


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
            ax.plot(g["v_mps"], g[f"p_{cls}"], SINTERED_STYLES[cls], color=c, mfc="none" if "removed" in cls else c,
                    ms=8 if cls == "bounce+1 removed" else 6, lw=0.8 if cls == "removal" else 1.5,
                    label=f"DEM {cls}" + {"stick": " (whatever is removed)",
                                          "removal": " (whatever the incident does)"}.get(cls, ""))
            ax.fill_between(g["v_mps"], g[f"p_{cls}_lo"], g[f"p_{cls}_hi"], color=c, alpha=0.15, lw=0)
        _experiment_panel(ax, g, EXPERIMENT_SINTERED, SINTERED_COLOURS,
                          f"{labels.get(name, name)}\n52 um incidents, {int(g['n'].iloc[0])} impacts a speed")
    axes[0][0].set_ylabel("probability (bars: speeds seen in the experiment, 3.1.4)")
    axes[0][-1].legend(fontsize=7, loc="center right")
    return _save(fig, path)


# --- calibration ---------------------------------------------------------------------------------
def calibrate(frames: dict, gammas: dict, batch: str, speed: float, phenomenon: str, probability: float) -> dict:
    """The surface energy at which ``phenomenon``'s probability for ``batch`` at ``speed`` equals
    ``probability``: the calibration variants' ensembles (variant -> outcomes DataFrame, variant ->
    gamma), interpolated linearly in log gamma between the two variants that bracket it."""
    pts = []
    for name, df in frames.items():
        if name not in gammas:
            continue
        g = df[(df["batch"] == batch) & np.isclose(df["v_mps"], speed)]
        if len(g) == 0:
            continue
        reg = regimes(g).iloc[0]
        pts.append((gammas[name], float(reg[f"p_{phenomenon}"]), int(reg["n"]), name))
    pts.sort()
    out = {"batch": batch, "speed_mps": speed, "phenomenon": phenomenon, "target_probability": probability,
           "points": [{"gamma_J_m2": g, "probability": p, "n": n, "variant": v} for g, p, n, v in pts],
           "gamma_J_m2": None}
    for (g0, p0, _, _), (g1, p1, _, _) in zip(pts, pts[1:]):
        if (p0 - probability) * (p1 - probability) <= 0 and p0 != p1:
            t = (probability - p0) / (p1 - p0)
            out["gamma_J_m2"] = float(math.exp(math.log(g0) + t * (math.log(g1) - math.log(g0))))
            break
    return out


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
