"""The fouling study's analysis: each impact classified, the ensembles as regime maps (thesis 3.1.3);
the figures are :mod:`postprocess.fouling_figures`.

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

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair

from .dump import dump_file, read_dump, read_local_dump
from .impact import printed_bed_energy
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
EXPERIMENT_SINTERED = {
    "bounce": (0.26, 2.50),
    "bounce+1 removed": (0.39, 4.02),
    "bounce+2 or more removed": (0.91, None),
}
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
    graph = (
        coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
        if len(pairs)
        else coo_matrix((n, n))
    )
    k, labels = connected_components(graph, directed=False)
    return k, labels, int(len(pairs))


def classify(
    final: dict,
    period: tuple,
    gravity: float,
    rise_height: float,
    incident_type: int = 2,
    bed_type: int = 1,
    reach: float = 0.0,
) -> dict:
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
    rises = np.where(vz_com > 0, vz_com**2 / (2.0 * gravity) if gravity > 0 else np.inf, -np.inf)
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
        "outcome": outcome,
        "incident": incident,
        "removed": int(removed.sum()),
        "removed_ids": [int(i) for i in np.asarray(final["id"])[removed]],
        "removed_mass_kg": float(m[removed].sum()),
        "carried_by_incident": int((bed & (labels == ci)).sum()) if leaves[ci] else 0,
        "loosened": int(loosened.sum()),
        "incident_in_bed": bool(grounded[ci]),
        "incident_vz_mps": float(vz[inc[0]]),
        "incident_rise_m": float(rises[ci]) if math.isfinite(rises[ci]) else None,
        "clusters": int(k),
        "contacts": n_contacts,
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
    vol = np.pi * ((r**2 * u2 - u2**3 / 3) - (r**2 * u1 - u1**3 / 3))
    return float(vol.sum() / (area * (b - a)))


def add_connectivity(summary_path: Path, period: tuple, d: float | None = None, run_dir: Path | None = None) -> dict:
    """Add to a settled bed's summary how connected it is: the fraction of its particles in the
    clusters that touch the plate (``connected_fraction``; a bed whose contacts opened while it was
    prepared has particles lying loose, and its impacts say little) and the number of clusters; and
    with the mean diameter ``d`` its porosity: the bulk solid fraction (:func:`bulk_solid_fraction`,
    2 d from the plate and the top) and the coordination number (2 contacts / particles). ``run_dir``:
    the settling's run (default: ``run/`` beside the summary)."""
    summary_path = Path(summary_path)
    s = json.loads(summary_path.read_text())
    tr = read_dump(dump_file(Path(run_dir) if run_dir is not None else summary_path.parent / "run", "dump.settled"))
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


#: the quantiles of the contacts' largest past overlap over their elastic limit that a bed's summary
#: gives, and the edges of its histogram (in units of the elastic limit)
HISTORY_QUANTILES = (0.1, 0.5, 0.9, 0.99)
HISTORY_BINS = (0.0, 0.25, 0.5, 0.75, 0.9, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 30.0, 100.0, math.inf)


def contact_history(st, run_dir: Path) -> dict:
    """A settled bed's history, as its particle-particle contacts hold it: each contact's largest past
    overlap delta_max (the law's history) over the elastic limit of its pair (eq 4.20's overlap for the
    two radii, :func:`liggghts_inputs.physics.theory.elastic_limit_overlap`); the share of contacts
    that have yielded (delta_max above it, the thesis law's criterion), the quantiles and a histogram
    of the ratio; and for a pressed bed (``st.press_stress``) the stress its lid reached: the mean
    force over the second half of the hold, and the largest, over the cell's area. None where the law's
    history holds no delta_max (laws other than the thesis's)."""
    if st.law != "gaebler":
        return {"history": None, "history_not_given_because": f"law {st.law}'s history holds no delta_max"}
    run_dir = Path(run_dir)
    contacts = read_local_dump(dump_file(run_dir, "dump.contacts"))
    tr = read_dump(dump_file(run_dir, "dump.settled"))
    radius = dict(zip(tr["id"][0].astype(int), tr["radius"][0]))
    ri = np.array([radius[int(i)] for i in contacts["c_contacts[1]"]])
    rj = np.array([radius[int(j)] for j in contacts["c_contacts[2]"]])
    m = st.bed.material
    limits = {}
    for a, b in set(zip(ri, rj)):
        pair = Pair(dataclasses.replace(m, d=float(2.0 * a)), dataclasses.replace(m, d=float(2.0 * b)))
        limits[(a, b)] = theory.elastic_limit_overlap(pair)
    d_el = np.array([limits[(a, b)] for a, b in zip(ri, rj)])
    ratio = contacts["c_contacts[4]"].to_numpy() / d_el
    counts, _ = np.histogram(ratio, bins=HISTORY_BINS)
    out = {
        "history": {
            "contacts": int(len(ratio)),
            "yielded_share": float(np.mean(ratio > 1.0)) if len(ratio) else None,
            "max_overlap_over_elastic_limit": {
                f"q{round(100 * q)}": float(np.quantile(ratio, q)) if len(ratio) else None for q in HISTORY_QUANTILES
            },
            "max_overlap_over_elastic_limit_largest": float(ratio.max()) if len(ratio) else None,
            "histogram": {"edges": [e if math.isfinite(e) else None for e in HISTORY_BINS], "counts": counts.tolist()},
            "definition": "per particle-particle contact: delta_max (the law's history) over the elastic "
            "limit overlap of its pair (eq 4.20); yielded: above 1",
        }
    }
    if st.press_stress:
        lines = json.loads((run_dir / "run.json").read_text())["printed"]["press.txt"].split("\n")
        log = np.array([[float(x) for x in ln.split()[:2]] for ln in lines if ln.strip()])
        area = st.press_force / st.press_stress
        hold = log[len(log) // 2 :, 1]
        out["press"] = {
            "target_stress_Pa": st.press_stress,
            "stress_Pa": float(hold.mean() / area),
            "largest_stress_Pa": float(log[:, 1].max() / area),
            "definition": "the lid's force over the cell's area: the mean over the second half of the hold, "
            "and the largest",
        }
    return out


def add_history(summary_path: Path, st, run_dir: Path | None = None) -> dict:
    """Add :func:`contact_history` to a settled bed's summary (``run_dir``: default ``run/`` beside it)."""
    summary_path = Path(summary_path)
    s = json.loads(summary_path.read_text())
    s.update(contact_history(st, Path(run_dir) if run_dir is not None else summary_path.parent / "run"))
    write_json(summary_path, s)
    return s


def final_state(run_dir: Path) -> dict:
    """The last frame of ``dump.final`` as a dict of 1-D arrays, and its time step (``step``)."""
    tr = read_dump(dump_file(run_dir, "dump.final"))
    out = {c: tr[c][-1] for c in ("id", "type", "mass", "radius", "x", "y", "z", "vx", "vy", "vz")}
    out["step"] = int(tr.steps[-1])
    return out


def summarise(imp, run_dir: Path, rise: float, dest: Path | None = None, reach: float = 0.0) -> dict:
    """Classify the impact ``imp`` (:class:`liggghts_inputs.studies.fouling.FoulingImpact`) run in
    ``run_dir`` and write ``summary.json`` beside it (default ``dest``: its parent); ``reach``: as
    :func:`classify`'s (:attr:`liggghts_inputs.studies.fouling.Study.classify_reach`)."""
    run_dir = Path(run_dir)
    dest = Path(dest) if dest is not None else run_dir.parent
    record = json.loads((run_dir / "run.json").read_text())
    s = imp.settling
    d_bed = s.bed.d
    final = final_state(run_dir)
    out = classify(final, s.bed.period(), s.gravity, rise * d_bed, reach=reach)
    ke_bed = printed_bed_energy(run_dir)  # (the final state's velocities are rounded to 10 um/s)
    inc = imp.projectile
    ke_in = 0.5 * inc.mass * imp.v**2
    summary = {
        "batch": imp.batch,
        "member": imp.member,
        "v_mps": imp.v,
        "incident_diameter_m": inc.d,
        "incident_mass_kg": inc.mass,
        "incident_kinetic_energy_J": ke_in,
        **out,
        "rebound_ratio": (out["incident_vz_mps"] / imp.v) if out["incident"] == "bounce" else None,
        "bed_kinetic_energy_end_J": ke_bed,
        "first_touch": record.get("first_touch"),
        "t_end_s": final["step"] * imp.dt,
        "dt_s": imp.dt,
        "steps": final["step"],
        "time_step_check": time_step_check(record),
        "classification": {
            "rise_bed_diameters": rise,
            "rise_height_m": rise * d_bed,
            "contact_reach": reach,
            "definition": __doc__.split("Classification of one impact", 1)[1].split("\n\n")[0],
        },
    }
    write_json(dest / "summary.json", from_record(summary, record, run_dir))
    return summary


def time_step_check(record: dict) -> dict | None:
    """What LIGGGHTS's time-step check (fix check/timestep/gran, in.bed_impact's ``ts_check``) said at
    the run's end: the time step over the Rayleigh time of the smallest particle, over the Hertz
    contact time at the fastest relative speed (at least the impact speed), and the fastest relative
    motion of a step over the neighbour skin. None for a run without the check."""
    text = (record.get("printed") or {}).get("timestep.txt")
    if not text:
        return None
    rayleigh, hertz, skin = (float(x) for x in text.split()[:3])
    return {
        "rayleigh_fraction": rayleigh,
        "hertz_fraction": hertz,
        "skin_fraction": skin,
        "definition": "LIGGGHTS's fix check/timestep/gran at the run's end: dt / Rayleigh time of the smallest "
        "particle, dt / Hertz time at the fastest relative speed (at least the impact's), the fastest relative "
        "motion of a step / the skin",
    }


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


#: the experiment's camera resolution: 64 pixels a millimetre in the 3D set-up (thesis 3.1.3, the
#: error analysis of the measured velocities), one pixel 15.6 um
CAMERA_PIXEL_M = 1.0e-3 / 64
#: the rise thresholds the classification's uncertainty is shown for [bed mean diameters]
RISE_THRESHOLDS = (0.25, 0.5, 1.0, 2.0)


def bounce_sensitivity(
    summaries, d_bed: float, thresholds=RISE_THRESHOLDS, pixel: float = CAMERA_PIXEL_M
) -> pd.DataFrame:
    """How many incidents bounce under other readings of "the incident left": per batch and speed, the
    bounces with the rise threshold at each of ``thresholds`` bed diameters ``d_bed`` (the study's is
    ``classify.rise``), and with a camera-like criterion (the incident's centre seen to rise by more
    than one ``pixel`` of the experiment's camera above where it turned), each with the probability's
    95 % Wilson interval. From the summaries alone: an incident bounces at threshold h if its cluster
    is off the plate's (``incident_in_bed`` false) and can rise ballistically at least h
    (``incident_rise_m``, from its final upward speed); nothing is run again."""
    rows = []
    for p in summaries:
        s = json.loads(Path(p).read_text())
        rise = s.get("incident_rise_m")
        free = not s["incident_in_bed"] and rise is not None
        row = {"batch": s["batch"], "v_mps": s["v_mps"], "member": s["member"]}
        for h in thresholds:
            row[f"rise{h:g}"] = bool(free and rise >= h * d_bed)
        row["camera"] = bool(free and rise >= pixel)
        rows.append(row)
    df = pd.DataFrame(rows)
    keys = [f"rise{h:g}" for h in thresholds] + ["camera"]
    out = []
    for (b, v), g in df.groupby(["batch", "v_mps"]):
        row = {"batch": b, "v_mps": v, "n": len(g)}
        for k in keys:
            n_b = int(g[k].sum())
            lo, hi = wilson(n_b, len(g))
            row.update({f"bounces_{k}": n_b, f"p_{k}_lo": lo, f"p_{k}_hi": hi})
        out.append(row)
    return pd.DataFrame(out)


def choose_bounce(outcomes: pd.DataFrame, batch: str) -> tuple[float, int] | None:
    """The impact the picture of a bounce shows: the speed at which most incidents of ``batch``
    bounced (the lowest of equal counts) and the first member that bounced there (None: none did)."""
    g = outcomes[(outcomes["batch"] == batch) & (outcomes["incident"] == "bounce")]
    if len(g) == 0:
        return None
    v = float(g.groupby("v_mps").size().idxmax())
    return v, int(g.loc[g["v_mps"] == v, "member"].min())


def choose_removal(outcomes: pd.DataFrame, batch: str) -> tuple[float, int] | None:
    """The impact the picture of a removal shows: the highest speed at which an impact of ``batch``
    removed a bed particle and the first member that did there (None: none did)."""
    g = outcomes[(outcomes["batch"] == batch) & (outcomes["removed"] > 0)]
    if len(g) == 0:
        return None
    row = g[g["v_mps"] == g["v_mps"].max()].sort_values("member").iloc[0]
    return float(row["v_mps"]), int(row["member"])


def collect(paths) -> pd.DataFrame:
    """One row per impact summary."""
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        rows.append(
            {
                k: s[k]
                for k in (
                    "batch",
                    "member",
                    "v_mps",
                    "incident_diameter_m",
                    "incident_mass_kg",
                    "incident_kinetic_energy_J",
                    "outcome",
                    "incident",
                    "removed",
                    "removed_mass_kg",
                    "loosened",
                    "rebound_ratio",
                    "bed_kinetic_energy_end_J",
                    "t_end_s",
                )
            }
        )
    return pd.DataFrame(rows).sort_values(["batch", "v_mps", "member"]).reset_index(drop=True)


def regimes(df: pd.DataFrame) -> pd.DataFrame:
    """Per batch and speed: counts and probabilities of stick, bounce and removal (the thesis's three
    phenomena; removal whatever the incident does) and of the four outcomes, with 95 % intervals."""
    rows = []
    for (b, v), g in df.groupby(["batch", "v_mps"]):
        n = len(g)
        row = {
            "batch": b,
            "v_mps": v,
            "n": n,
            "mean_diameter_um": 1e6 * g["incident_diameter_m"].mean(),
            "mean_removed": g["removed"].mean(),
            "max_removed": int(g["removed"].max()),
        }
        phen = {
            "stick": g["incident"].eq("stick") & g["removed"].eq(0),
            "bounce": g["incident"].eq("bounce") & g["removed"].eq(0),
            "removal": g["removed"].gt(0),
        }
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
            rows.append(
                {
                    "batch": b,
                    "phenomenon": name,
                    "dem_lowest_mps": float(seen.min()) if len(seen) else None,
                    "dem_highest_mps": float(seen.max()) if len(seen) else None,
                    "experiment_lowest_mps": exp[0],
                    "experiment_highest_mps": exp[1],
                }
            )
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
        rows.append(
            {
                "batch": b,
                "mean_diameter_um": 1e6 * g["incident_diameter_m"].mean(),
                "dem_onset_speed_mps": v0,
                "dem_kinetic_energy_J": ke,
                "experiment_diameter_um": exp[0],
                "experiment_onset_speed_mps": exp[1],
                "experiment_kinetic_energy_J": exp[2],
            }
        )
    return pd.DataFrame(rows)


# --- figures ------------------------------------------------------------------------------------

# --- the sintered bed (thesis 3.1.4) ------------------------------------------------------------
#: the sintered bed's classes (Fig 3.11): the incident bounces and removes none, one, or two or more
SINTERED_CLASSES = {"bounce": (0, 0), "bounce+1 removed": (1, 1), "bounce+2 or more removed": (2, None)}


def sintered_regimes(df: pd.DataFrame) -> pd.DataFrame:
    """Per speed: the probabilities of Fig 3.11's classes (the incident bounces and removes 0, 1, or 2
    or more bed particles), of a stick (whatever is removed, a class the experiment never saw) and
    of removal (whatever the incident does), with 95 % Wilson intervals."""
    rows = []
    for v, g in df.groupby("v_mps"):
        n = len(g)
        row = {"v_mps": v, "n": n, "mean_removed": g["removed"].mean(), "max_removed": int(g["removed"].max())}
        bounce = g["incident"].eq("bounce")
        sel = {
            name: bounce & g["removed"].ge(lo) & (g["removed"].le(hi) if hi is not None else True)
            for name, (lo, hi) in SINTERED_CLASSES.items()
        }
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
        rows.append(
            {
                "class": name,
                "dem_lowest_mps": float(seen.min()) if len(seen) else None,
                "dem_highest_mps": float(seen.max()) if len(seen) else None,
                "experiment_lowest_mps": exp[0],
                "experiment_highest_mps": exp[1],
            }
        )
    return pd.DataFrame(rows)


# --- the mechanism study ------------------------------------------------------------------------
def mechanisms(frames: dict, beds: dict, labels: dict, sintered: set, speeds=None) -> pd.DataFrame:
    """Per entry (``frames``: name -> its outcomes), batch and speed (only those in ``speeds``, to a
    millionth, if given: the configured study maps more): the probability that the incident
    bounces (whatever it removes) and that removal happens, with 95 % Wilson intervals, the mean
    rebound ratio of the bounces and the mean number removed; beside them the bed's solid fraction,
    coordination number and connected fraction (``beds``: name -> its bed summary) and whether the
    experiment saw the incident bounce at that speed (thesis 3.1.3 for a powdery bed, 3.1.4 for the
    entries in ``sintered``: its bed always gave the incident back)."""
    rows = []
    for name, df in frames.items():
        for (b, v), g in df.groupby(["batch", "v_mps"]):
            if speeds is not None and not any(math.isclose(v, s, rel_tol=1e-6) for s in speeds):
                continue
            n = len(g)
            bounce = g["incident"].eq("bounce")
            removal = g["removed"].gt(0)
            if name in sintered:
                lo_hi = (min(r[0] for r in EXPERIMENT_SINTERED.values()), None)
            else:
                lo_hi = EXPERIMENT_POWDERY.get(b, {}).get("bounce", (None, None))
            bed = beds.get(name, {})
            row = {
                "entry": name,
                "label": labels.get(name, name),
                "batch": b,
                "v_mps": v,
                "n": n,
                "bed_solid_fraction": bed.get("solid_fraction"),
                "bed_coordination_number": bed.get("coordination_number"),
                "bed_connected_fraction": bed.get("connected_fraction"),
            }
            for key, sel in (("bounce", bounce), ("removal", removal)):
                k = int(sel.sum())
                lo, hi = wilson(k, n)
                row.update({f"p_{key}": k / n, f"p_{key}_lo": lo, f"p_{key}_hi": hi})
            row["mean_rebound_ratio"] = float(g.loc[bounce, "rebound_ratio"].mean()) if bounce.any() else None
            row["mean_removed"] = float(g["removed"].mean())
            row["experiment_bounce_lowest_mps"] = lo_hi[0]
            row["experiment_bounce_highest_mps"] = lo_hi[1]
            row["experiment_bounces_here"] = (lo_hi[0] is None or v >= lo_hi[0]) and (lo_hi[1] is None or v <= lo_hi[1])
            rows.append(row)
    return pd.DataFrame(rows)


# --- the bed-history study -----------------------------------------------------------------------
def history_beds(beds: dict, labels: dict, stresses: dict) -> pd.DataFrame:
    """One row per entry of the bed-history study (``beds``: name -> its bed summary, with
    :func:`contact_history`'s fields): its consolidation stress (configured and reached), the bed's
    solid fraction, coordination number and connected fraction, its contacts, the share of them that
    have yielded and the quantiles of their largest past overlap over the elastic limit."""
    rows = []
    for name, s in beds.items():
        h = s.get("history") or {}
        q = h.get("max_overlap_over_elastic_limit") or {}
        rows.append(
            {
                "entry": name,
                "label": labels.get(name, name),
                "consolidation_stress_Pa": stresses.get(name, 0.0),
                "reached_stress_Pa": (s.get("press") or {}).get("stress_Pa"),
                "solid_fraction": s.get("solid_fraction"),
                "coordination_number": s.get("coordination_number"),
                "connected_fraction": s.get("connected_fraction"),
                "contacts": h.get("contacts"),
                "yielded_share": h.get("yielded_share"),
                **{f"overlap_over_limit_{k}": v for k, v in q.items()},
                "overlap_over_limit_largest": h.get("max_overlap_over_elastic_limit_largest"),
            }
        )
    return pd.DataFrame(rows)


def history_table(frames: dict, beds: dict, labels: dict, stresses: dict, speeds) -> pd.DataFrame:
    """The bed-history study's outcomes: :func:`mechanisms`'s table of its entries at ``speeds``, with
    each entry's consolidation stress and the share of its bed's contacts that have yielded."""
    table = mechanisms(frames, beds, labels, set(), speeds=speeds)
    table.insert(2, "consolidation_stress_Pa", table["entry"].map(stresses))
    yielded = {k: (v.get("history") or {}).get("yielded_share") for k, v in beds.items()}
    table.insert(3, "bed_yielded_share", table["entry"].map(yielded))
    return table


#: the experiment's observations a fouling map is held to, per batch (EXPERIMENT_POWDERY): name ->
#: (phenomenon, which end of its range, whether the phenomenon's probability rises through the
#: speed (an onset) or falls through it (a range's end))
OBSERVATIONS = {
    "bounce_onset": ("bounce", 0, "rises"),
    "bounce_end": ("bounce", 1, "falls"),
    "removal_onset": ("removal", 0, "rises"),
}


def plane_table(frames: dict, points: list[dict], level: float) -> pd.DataFrame:
    """The calibration plane (liggghts_inputs/studies/history.py, ``plane_points``): for each point
    (surface energy factor, consolidation stress), batch and observation of the experiment
    (:data:`OBSERVATIONS`), the phenomenon's probability at the observed speed with its 95 % interval.
    The map meets an onset where that probability reaches ``level`` (the phenomenon starts at the
    observed speed: above it, the map's onset is lower; below, higher) and a range's end where it
    falls to it; ``side`` is p - level. ``frames``: each variant's impact table (:func:`collect`)."""
    rows = []
    for pt in points:
        reg = regimes(frames[pt["variant"]]).set_index("v_mps")
        for obs, (phen, end, _) in OBSERVATIONS.items():
            v = EXPERIMENT_POWDERY[pt["batch"]][phen][end]
            match = [u for u in reg.index if math.isclose(u, v, rel_tol=1e-9)]
            if not match:
                raise ValueError(
                    f"plane point {pt['variant']}: no impacts at {v} m/s, the experiment's {obs} of "
                    f"{pt['batch']} (fouling.history.plane.batches.{pt['batch']}.speeds)"
                )
            r = reg.loc[match[0]]
            p = float(r[f"p_{phen}"])
            rows.append(
                {
                    **{k: pt[k] for k in ("variant", "batch", "gamma_factor", "gamma", "stress_Pa")},
                    "observation": obs,
                    "v_mps": v,
                    "n": int(r["n"]),
                    "p": p,
                    "p_lo": float(r[f"p_{phen}_lo"]),
                    "p_hi": float(r[f"p_{phen}_hi"]),
                    "side": p - level,
                }
            )
    return pd.DataFrame(rows)


def plane_fit(table: pd.DataFrame, batch: str, level: float) -> pd.DataFrame:
    """How far each point of the plane is from meeting ``batch``'s observations: the sum over them of
    (p - level)^2, smallest first (the point the plane calibrates to on that batch)."""
    g = table[table["batch"] == batch]
    score = g.assign(sq=(g["p"] - level) ** 2).groupby(["gamma_factor", "stress_Pa"])["sq"].sum()
    return score.rename("misfit").sort_values().reset_index()


# --- the single contact ---------------------------------------------------------------------------
def single_contact_table(summaries) -> pd.DataFrame:
    """One row per single-contact summary (liggghts_inputs/runs/single_contact.py): the sticking velocity
    from the engine (bisection), the ODE and the closed form, their ratios, and the yield velocity."""
    rows = []
    for s in summaries:
        eng, ode, closed = (
            s["sticking_velocity_engine_mps"],
            s["sticking_velocity_ode_mps"],
            s["sticking_velocity_closed_form_mps"],
        )
        rows.append(
            {
                "law": s["law"],
                "batch": s["batch"],
                "contact": s["contact"],
                "incident_diameter_um": 1e6 * s["incident_diameter_m"],
                "target_diameter_um": 1e6 * s["target_diameter_m"] if s["target_diameter_m"] else None,
                "v_stick_engine_mps": eng,
                "v_stick_engine_lo_mps": s["sticking_velocity_engine_bracket_mps"][0],
                "v_stick_engine_hi_mps": s["sticking_velocity_engine_bracket_mps"][1],
                "engine_not_found": s.get("sticking_velocity_engine_not_found"),
                "v_stick_ode_mps": ode,
                "engine_over_ode": eng / ode if eng else None,
                "v_stick_closed_form_mps": closed,
                "engine_over_closed_form": eng / closed if (eng and closed) else None,
                "ode_over_closed_form": ode / closed if closed else None,
                "v_yield_mps": s["yield_velocity_mps"],
                "engine_runs": len(s["runs"]),
            }
        )
    return pd.DataFrame(rows).sort_values(["law", "contact", "batch"]).reset_index(drop=True)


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
    out = {
        "batch": batch,
        "speed_mps": speed,
        "phenomenon": phenomenon,
        "target_probability": probability,
        "points": [{"gamma_J_m2": g, "probability": p, "n": n, "variant": v} for g, p, n, v in pts],
        "gamma_J_m2": None,
    }
    for (g0, p0, _, _), (g1, p1, _, _) in zip(pts, pts[1:]):
        if (p0 - probability) * (p1 - probability) <= 0 and p0 != p1:
            t = (probability - p0) / (p1 - p0)
            out["gamma_J_m2"] = float(math.exp(math.log(g0) + t * (math.log(g1) - math.log(g0))))
            break
    return out
