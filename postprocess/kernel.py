"""What a fouling model needs from a regime map (docs/fouling.md, "The deposition kernel"): per batch
and speed, how likely the incident is to stay and how much of the layer it takes with it.

- :func:`kernel_table`: for each batch and speed of a map's impacts (:func:`postprocess.fouling.collect`),
  P(stick) (the incident stays, whatever it removes), P(bounce) (it leaves), P(removal) (bed particles
  leave), each with its exact-coverage Wilson interval; the mean number and mass of removed bed
  particles and the net deposited mass per impact (the incident's mass if it stays, minus the mass
  it removes), each with a bootstrap interval over the ensemble's members.
- :func:`fit_kernel`: closed forms a deposition model can use: P(stick)(v) logistic in ln v per batch
  (a critical speed v_c where half the incidents stay, and a width w in ln v), and the removed mass
  per impact a power law of the incident's kinetic energy above an onset energy, each with intervals
  from refitting bootstrap resamples of the members (kept, so that anything computed from the fits
  carries them); the dimensionless collapse of the three batches' sticking in E_k / (gamma d^2).
- :func:`evaluate` and :func:`flow`: the kernel at any diameter and speed (the table read linearly in
  ln d between the batches' means and in ln v between the speeds, held beyond them) and over a flow's
  speed and size distributions, with intervals from the bootstrap's tables.

Units: SI throughout (m, m/s, kg, J); the tables' column names carry them.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import minimize
from scipy.special import expit

from .fouling import wilson

#: the interval of every estimate
LEVEL = 0.95


def _members(df: pd.DataFrame) -> pd.DataFrame:
    """Per impact: whether the incident stays, whether it removed anything, and its net deposited mass."""
    incident_mass = df["incident_mass_kg"].astype(float)
    stays = df["incident"].eq("stick")
    removed_mass = df["removed_mass_kg"].astype(float)
    return df.assign(
        stays=stays,
        removes=df["removed"].gt(0),
        net_deposited_mass_kg=incident_mass * stays - removed_mass,
    )


def _bootstrap_mean(values: np.ndarray, rng: np.random.Generator, n_boot: int) -> tuple[float, float]:
    if len(values) == 0:
        return (math.nan, math.nan)
    draws = rng.choice(values, size=(n_boot, len(values)), replace=True).mean(axis=1)
    tail = 100 * (1 - LEVEL) / 2
    return float(np.percentile(draws, tail)), float(np.percentile(draws, 100 - tail))


def kernel_table(df: pd.DataFrame, n_boot: int = 2000, seed: int = 1) -> pd.DataFrame:
    """The kernel of one map's impacts ``df`` (:func:`postprocess.fouling.collect`), one row per batch
    and speed (module docstring; the bootstrap's generator seeded by ``seed``, so the table is the
    same each time)."""
    rng = np.random.default_rng(seed)
    rows = []
    for (b, v), g in _members(df).groupby(["batch", "v_mps"]):
        n = len(g)
        row = {
            "batch": b,
            "v_mps": float(v),
            "n": n,
            "mean_diameter_m": float(g["incident_diameter_m"].mean()),
            "mean_incident_mass_kg": float(g["incident_mass_kg"].mean()),
            "mean_kinetic_energy_J": float(g["incident_kinetic_energy_J"].mean()),
        }
        for name, sel in (("stick", g["stays"]), ("bounce", ~g["stays"]), ("removal", g["removes"])):
            k = int(sel.sum())
            lo, hi = wilson(k, n)
            row.update({f"p_{name}": k / n, f"p_{name}_lo": lo, f"p_{name}_hi": hi})
        for col, prefix, unit in (
            ("removed", "mean_removed", ""),
            ("removed_mass_kg", "mean_removed_mass", "_kg"),
            ("net_deposited_mass_kg", "mean_net_deposited_mass", "_kg"),
        ):
            vals = g[col].to_numpy(dtype=float)
            lo, hi = _bootstrap_mean(vals, rng, n_boot)
            row.update({f"{prefix}{unit}": float(vals.mean()), f"{prefix}_lo{unit}": lo, f"{prefix}_hi{unit}": hi})
        row["net_deposited_fraction"] = row["mean_net_deposited_mass_kg"] / row["mean_incident_mass_kg"]
        rows.append(row)
    return pd.DataFrame(rows)


# --- closed forms ---------------------------------------------------------------------------------
def _logistic(x: np.ndarray, x_c: float, w: float) -> np.ndarray:
    """P(stick) as a function of ln v (or ln of a dimensionless energy): 1 below x_c, 0 above."""
    return expit(-(x - x_c) / w)


def _logistic_bounds(x: np.ndarray) -> tuple[list[tuple[float, float]], float]:
    """The fit's bounds of x_c (the data's range widened by its span) and of ln w (a thousandth of the
    span to ten spans), and the span."""
    lo, hi = float(x.min()), float(x.max())
    span = max(hi - lo, 1e-3)
    return [(lo - span, hi + span), (math.log(span / 1000), math.log(10 * span))], span


def _fit_logistic(x: np.ndarray, stays: np.ndarray, centre: str, width: str) -> dict | None:
    """Maximum likelihood of :func:`_logistic` for the 0/1 outcomes ``stays`` at ``x``, within
    :func:`_logistic_bounds` (so that a map whose outcomes separate at one speed, for which the
    likelihood has no maximum, gets the sharpest step there), as ``{centre: exp(x_c), width: w,
    "deviance": ..., "at_bound": ...}``; ``at_bound``: the fit stopped at a bound, so the map holds no
    transition it can locate (the half point lies outside the speeds, or the step is sharper than the
    speeds resolve). None if the data hold no transition (every incident stays, or none)."""
    if stays.all() or not stays.any():
        return None
    bounds, span = _logistic_bounds(x)

    def nll(p):
        q = np.clip(_logistic(x, p[0], math.exp(p[1])), 1e-12, 1 - 1e-12)
        return -float(np.sum(stays * np.log(q) + (~stays) * np.log(1 - q)))

    mid = 0.5 * (float(x[stays].max()) + float(x[~stays].min()))
    start = [min(max(mid, bounds[0][0]), bounds[0][1]), math.log(span / 10)]
    best = minimize(nll, start, method="L-BFGS-B", bounds=bounds)
    x_c, ln_w = float(best.x[0]), float(best.x[1])
    near = 1e-6 * span
    at_bound = any(
        abs(val - edge) < tol for val, bnd, tol in ((x_c, bounds[0], near), (ln_w, bounds[1], 1e-3)) for edge in bnd
    )
    return {centre: math.exp(x_c), width: math.exp(ln_w), "deviance": 2.0 * float(best.fun), "at_bound": at_bound}


def _fit_removal(energy: np.ndarray, mass: np.ndarray) -> dict | None:
    """The removed mass per impact against the incident's kinetic energy: m = A (E - E_0)^b above the
    onset E_0, fitted by least squares in log to the ensembles' means (``energy``, ``mass``: one per
    ensemble, ascending), E_0 searched within the map's bracket of the onset (between the highest
    energy below the first removal and that first one; below the first if removal starts at the map's
    lowest). None with fewer than three ensembles that remove (three parameters)."""
    hit = np.flatnonzero(mass > 0)
    if len(hit) < 3:
        return None
    first = hit[0]
    lo = energy[first - 1] if first > 0 else 0.1 * energy[first]
    above = mass > 0
    x, y = energy[above], np.log(mass[above])
    best = None
    for e0 in np.geomspace(lo, energy[first] * (1 - 1e-6), 400):
        b, log_a = np.polyfit(np.log(x - e0), y, 1)
        res = float(np.sum((log_a + b * np.log(x - e0) - y) ** 2))
        if best is None or res < best[0]:
            best = (res, e0, log_a, b)
    _, e0, log_a, b = best
    return {"onset_energy_J": float(e0), "prefactor_kg": float(math.exp(log_a)), "exponent": float(b)}


def _resample(df: pd.DataFrame, rng: np.random.Generator) -> pd.DataFrame:
    """The members of each batch and speed drawn again with replacement."""
    parts = [g.iloc[rng.integers(0, len(g), len(g))] for _, g in df.groupby(["batch", "v_mps"])]
    return pd.concat(parts, ignore_index=True)


def _fits(m: pd.DataFrame, gamma: float) -> dict:
    """Every closed form of one sample of members (see :func:`fit_kernel`)."""
    m = m.assign(ln_x=np.log(m["incident_kinetic_energy_J"] / (gamma * m["incident_diameter_m"] ** 2)))
    out = {"batches": {}, "collapse": {"batches": {}}}
    for b, g in m.groupby("batch"):
        means = g.groupby("v_mps").agg(E=("incident_kinetic_energy_J", "mean"), M=("removed_mass_kg", "mean"))
        stays = g["stays"].to_numpy()
        out["batches"][b] = {
            "mean_diameter_m": float(g["incident_diameter_m"].mean()),
            "sticking": _fit_logistic(np.log(g["v_mps"].to_numpy()), stays, "v_c_mps", "width_ln_v"),
            "removal": _fit_removal(means["E"].to_numpy(), means["M"].to_numpy()),
        }
        out["collapse"]["batches"][b] = _fit_logistic(g["ln_x"].to_numpy(), stays, "x_c", "width")
    out["collapse"]["pooled"] = _fit_logistic(m["ln_x"].to_numpy(), m["stays"].to_numpy(), "x_c", "width")
    return out


def fit_kernel(df: pd.DataFrame, gamma: float, n_boot: int = 200, seed: int = 1) -> dict:
    """The closed forms of one map's impacts ``df`` (module docstring): the fits of all members, the
    same fits of ``n_boot`` bootstrap resamples (members drawn again within each batch and speed;
    kept under ``replicates``), and their 95 % intervals. ``gamma``: the surface energy [J/m^2] of the
    collapse's E_k / (gamma d^2). The collapse holds if one logistic in ln(E_k / (gamma d^2)) fits all
    batches nearly as well as one per batch: ``collapse.likelihood_ratio`` is the pooled deviance less
    the batches' summed (about chi-squared with 2 (batches - 1) degrees of freedom if it holds)."""
    m = _members(df)
    rng = np.random.default_rng(seed)
    best = _fits(m, gamma)
    reps = [_fits(_members(_resample(df, rng)), gamma) for _ in range(n_boot)]
    c = best["collapse"]
    if c["pooled"] is not None and all(v is not None for v in c["batches"].values()):
        c["likelihood_ratio"] = c["pooled"]["deviance"] - sum(v["deviance"] for v in c["batches"].values())
        c["degrees_of_freedom"] = 2 * (len(c["batches"]) - 1)
    best["intervals"] = _intervals(best, reps)
    best["replicates"] = reps
    best["gamma_J_per_m2"] = gamma
    best["level"] = LEVEL
    return best


def _get(fit: dict, path: tuple):
    for k in path:
        if fit is None:
            return None
        fit = fit.get(k)
    return fit


def _intervals(best: dict, reps: list[dict]) -> dict:
    """Percentile intervals of every fitted number over the replicates (a replicate with no
    transition is left out of that number's interval; ``n`` says how many counted)."""
    paths = []
    for b, f in best["batches"].items():
        for part in ("sticking", "removal"):
            for k, val in (f[part] or {}).items():
                if not isinstance(val, bool):
                    paths.append(("batches", b, part, k))
    for k, val in (best["collapse"]["pooled"] or {}).items():
        if not isinstance(val, bool):
            paths.append(("collapse", "pooled", k))
    out = {}
    tail = 100 * (1 - LEVEL) / 2
    for p in paths:
        vals = np.array([v for v in (_get(r, p) for r in reps) if v is not None], dtype=float)
        if len(vals):
            out["/".join(p)] = {
                "lo": float(np.percentile(vals, tail)),
                "hi": float(np.percentile(vals, 100 - tail)),
                "n": len(vals),
            }
    return out


# --- the kernel anywhere, and over a flow ---------------------------------------------------------
#: what :func:`evaluate` interpolates: dimensionless per impact, so that a diameter between the
#: batches' is read at its own incident mass
_SHARES = ("p_stick", "p_stick_lo", "p_stick_hi", "removed_fraction", "net_deposited_fraction")


def _shares(table: pd.DataFrame) -> pd.DataFrame:
    return table.assign(removed_fraction=table["mean_removed_mass_kg"] / table["mean_incident_mass_kg"])


def replicates(df: pd.DataFrame, n_boot: int = 200, seed: int = 2) -> list[pd.DataFrame]:
    """``n_boot`` kernel tables of bootstrap resamples of the members (each batch and speed drawn
    again with replacement): the spread of the masses computed from the kernel."""
    rng = np.random.default_rng(seed)
    return [kernel_table(_resample(df, rng), n_boot=1, seed=k) for k in range(n_boot)]


def grids(table: pd.DataFrame) -> dict:
    """Each of :data:`_SHARES` as (ln d of the batches, ln v of the speeds every batch was mapped at,
    values[batch, speed]): what :func:`read` interpolates."""
    t = _shares(table)
    ds = t.groupby("batch")["mean_diameter_m"].mean()
    out = {}
    for name in _SHARES:
        grid = t.pivot(index="batch", columns="v_mps", values=name).dropna(axis=1)
        d = ds.reindex(grid.index).to_numpy()
        order = np.argsort(d)
        out[name] = (np.log(d[order]), np.log(grid.columns.to_numpy(dtype=float)), grid.to_numpy()[order])
    return out


def _bilinear(ln_d: np.ndarray, ln_v: np.ndarray, grid: tuple) -> np.ndarray:
    """Linear in ln d between the batches and in ln v between the speeds, held beyond the ends."""
    gd, gv, values = grid
    along_v = np.array([np.interp(ln_v, gv, row) for row in values])  # (batches, points)
    if len(gd) == 1:
        return along_v[0]
    x = np.clip(ln_d, gd[0], gd[-1])
    i = np.clip(np.searchsorted(gd, x, side="right") - 1, 0, len(gd) - 2)
    t = (x - gd[i]) / (gd[i + 1] - gd[i])
    cols = np.arange(len(x))
    return (1 - t) * along_v[i, cols] + t * along_v[i + 1, cols]


def read(g: dict, d: np.ndarray, v: np.ndarray, rho: float) -> dict:
    """One kernel's :func:`grids` at diameters ``d`` [m] and speeds ``v`` [m/s]: P(stick) with its
    Wilson bounds, the removed and the net deposited mass per impact [kg], the incident's mass."""
    ln_d, ln_v = np.log(d), np.log(v)
    mass = rho * np.pi / 6.0 * d**3
    s = {k: _bilinear(ln_d, ln_v, g[k]) for k in _SHARES}
    return {
        "p_stick": s["p_stick"],
        "p_stick_lo": s["p_stick_lo"],
        "p_stick_hi": s["p_stick_hi"],
        "removed_mass_kg": s["removed_fraction"] * mass,
        "net_deposited_mass_kg": s["net_deposited_fraction"] * mass,
        "incident_mass_kg": mass,
    }


def evaluate(table: pd.DataFrame, reps: list[pd.DataFrame], d, v, rho: float) -> dict:
    """The kernel at diameter(s) ``d`` [m] and speed(s) ``v`` [m/s] of incidents of density ``rho``
    [kg/m^3], read from the kernel table (:func:`read`: linear in ln d between the batches' mean
    diameters and in ln v between the speeds, held beyond them; the masses as shares of the incident's
    mass): P(stick) with the table's Wilson bounds read the same way; the removed and the net
    deposited mass per impact [kg], each with the 95 % interval of the same reading of the bootstrap's
    tables (``<name>_lo``, ``<name>_hi``); ``inside``: whether (d, v) lies within the map."""
    d, v = (np.atleast_1d(x).astype(float) for x in np.broadcast_arrays(np.asarray(d, float), np.asarray(v, float)))
    g = grids(table)
    out = read(g, d, v, rho)
    spread = [read(grids(r), d, v, rho) for r in reps]
    tail = 100 * (1 - LEVEL) / 2
    for k in ("removed_mass_kg", "net_deposited_mass_kg"):
        stack = np.array([r[k] for r in spread] or [out[k]])
        out[f"{k}_lo"] = np.percentile(stack, tail, axis=0)
        out[f"{k}_hi"] = np.percentile(stack, 100 - tail, axis=0)
    gd, gv, _ = g["p_stick"]
    eps = 1e-9
    out["inside"] = (
        (np.log(d) >= gd[0] - eps)
        & (np.log(d) <= gd[-1] + eps)
        & (np.log(v) >= gv[0] - eps)
        & (np.log(v) <= gv[-1] + eps)
    )
    return out


def draw(spec: dict, n: int, rng: np.random.Generator) -> np.ndarray:
    """``n`` samples of a distribution: ``{"lognormal": {"mean": m, "sd": s}}`` (the samples' mean
    and standard deviation), ``{"normal": {"mean": m, "sd": s}}`` (truncated at zero) or
    ``{"samples": [...]}`` (drawn from with replacement)."""
    if "samples" in spec:
        vals = np.asarray(spec["samples"], dtype=float)
        if len(vals) == 0 or not np.all(vals > 0):
            raise ValueError(f"samples {spec['samples']!r}: positive numbers")
        return rng.choice(vals, size=n, replace=True)
    kind, p = next(iter(spec.items()))
    mean, sd = float(p["mean"]), float(p["sd"])
    if not (mean > 0 and sd >= 0):
        raise ValueError(f"{kind}: mean {mean} > 0 and sd {sd} >= 0")
    if kind == "lognormal":
        s2 = math.log(1 + (sd / mean) ** 2)
        return rng.lognormal(math.log(mean) - s2 / 2, math.sqrt(s2), size=n)
    if kind == "normal":
        x = rng.normal(mean, sd, size=n)
        while (x <= 0).any():
            x[x <= 0] = rng.normal(mean, sd, size=int((x <= 0).sum()))
        return x
    raise ValueError(f"unknown distribution {kind!r} (lognormal, normal or samples)")


def flow(
    table: pd.DataFrame,
    reps: list[pd.DataFrame],
    speeds: dict,
    sizes: dict,
    rho: float,
    n: int = 20000,
    seed: int = 1,
    rep_grids: list[dict] | None = None,
) -> dict:
    """The kernel over a flow: incidents of diameters drawn from ``sizes`` and speeds from ``speeds``
    (:func:`draw`), independent, ``n`` of them (the generator seeded by ``seed``). The expected P(stick)
    (its bounds: the table's Wilson bounds averaged over the draws, conservative), the net deposited
    mass per impact [kg] and per unit of arriving mass [-] (their intervals: the same averages over
    the bootstrap's tables), and the share of the draws outside the map (read at its edge).
    ``rep_grids``: the bootstrap tables' :func:`grids`, if already made (:func:`sweep` makes them once)."""
    rng = np.random.default_rng(seed)
    d, v = draw(sizes, n, rng), draw(speeds, n, rng)
    e = evaluate(table, [], d, v, rho)
    mass = e["incident_mass_kg"]
    out = {k: float(e[k].mean()) for k in ("p_stick", "p_stick_lo", "p_stick_hi", "net_deposited_mass_kg")}
    out["net_deposited_fraction"] = float(e["net_deposited_mass_kg"].sum() / mass.sum())
    per_rep = [read(g, d, v, rho)["net_deposited_mass_kg"] for g in (rep_grids or [grids(r) for r in reps])]
    tail = 100 * (1 - LEVEL) / 2
    for k, vals in (
        ("net_deposited_mass_kg", np.array([x.mean() for x in per_rep])),
        ("net_deposited_fraction", np.array([x.sum() / mass.sum() for x in per_rep])),
    ):
        out[f"{k}_lo"], out[f"{k}_hi"] = float(np.percentile(vals, tail)), float(np.percentile(vals, 100 - tail))
    out.update(
        {
            "mean_diameter_m": float(d.mean()),
            "mean_speed_mps": float(v.mean()),
            "draws": n,
            "outside_map": float(1.0 - e["inside"].mean()),
        }
    )
    return out


def sweep(
    table: pd.DataFrame, reps: list[pd.DataFrame], sizes: dict, means, spread: float, rho: float, n: int = 5000
) -> pd.DataFrame:
    """:func:`flow` for each batch's sizes (``sizes``: batch -> a :func:`draw` spec) and log-normal
    speeds of each mean in ``means`` [m/s] with standard deviation ``spread`` times the mean."""
    rows, rep_grids = [], [grids(r) for r in reps]
    for b, spec in sizes.items():
        for m in means:
            speeds = {"lognormal": {"mean": float(m), "sd": spread * float(m)}}
            rows.append({"batch": b, **flow(table, reps, speeds, spec, rho, n=n, rep_grids=rep_grids)})
    return pd.DataFrame(rows)


def write_fit(fit: dict, path: Path) -> Path:
    Path(path).write_text(json.dumps(fit, indent=1, sort_keys=True) + "\n")
    return Path(path)
