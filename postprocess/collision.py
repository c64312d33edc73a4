"""How a single collision is measured: the summary of its dump.

:func:`summarise` reads a collision's run directory (``liggghts_inputs.runs.collision.simulate``)
and writes, beside it, what the figures read: the contact time, normal restitution, maximal
overlap and force, plastic overlap, yield, time step, an energy ledger, and the provenance of
the run (``summary.json``), and the time series of overlap, force and energies (``timeseries.csv.gz``).

Contact start and end are the zero crossings of the overlap, interpolated
linearly between the two steps around each crossing.

What a summary says depends on what its law can say (:mod:`liggghts_inputs.physics.laws`): a pair still held
at the end of the run (its normal force a tension: an adhesive neck or a JKR contact holds on past
touching) is ``stuck``, with no restitution, contact end or contact time; ``yielded`` and
``elastic_limit_overlap_m`` follow the law's own yield criterion (the thesis law's eq 4.8,
thornton_ning's limiting contact pressure) and are None for a law whose contacts cannot yield (hertz,
hooke); ``plastic_overlap_theory_m`` is the law's permanent overlap (the thesis law's delta_p, eq 4.14;
thornton_ning's offset of the JKR curve it unloads on), None without plasticity; ``plastic_overlap_m``,
delta_p measured on the Hertzian unloading branch, exists for the thesis law only.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from liggghts_inputs.engine.launch import read_record
from liggghts_inputs.physics import laws, theory
from liggghts_inputs.runs.collision import Collision

from .dump import Trajectory, dump_file, read_dump
from .summary import from_record, write_json

#: solid sphere: I = (2/5) m r^2
INERTIA_FACTOR = 0.4
#: a pair is free at the end of its run when its normal force is at most this fraction of the largest
#: force of the run (the contact's, or an applied pull's)
FREE_FORCE = 1e-9


def summarise(col: Collision, run_dir: Path, dest: Path | None = None) -> dict:
    """Summarise the collision run in ``run_dir`` into ``dest`` (default: the run directory's
    parent): summary.json and timeseries.csv.gz. The summary's ``parameters`` and ``provenance``
    are the run's own (run.json)."""
    run_dir = Path(run_dir)
    dest = Path(dest) if dest is not None else run_dir.parent
    record = read_record(run_dir)
    traj = read_dump(dump_file(run_dir, "dump.collision"))
    summary, series = analyse(traj, col)
    from_record(summary, record, run_dir)
    summary["run"]["engine_restitution"] = record.get("engine", {}).get("restitution")
    dest.mkdir(parents=True, exist_ok=True)
    rows = np.column_stack([series[k] for k in series])
    tmp = dest / ".timeseries.partial.csv.gz"  # (numpy gzips a name ending in .gz)
    np.savetxt(tmp, rows, delimiter=",", header=",".join(series), comments="", fmt="%.10e")
    tmp.replace(dest / "timeseries.csv.gz")
    write_json(dest / "summary.json", summary)
    return summary


def _crossing(t, d, i):
    """Time where d crosses 0 between frames i-1 and i (linear interpolation)."""
    return t[i - 1] + (0.0 - d[i - 1]) / (d[i] - d[i - 1]) * (t[i] - t[i - 1])


def _peak(t, y):
    """Maximum of y refined by the parabola through the largest sample and its neighbours."""
    i = int(np.argmax(y))
    if 0 < i < len(y) - 1:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        den = y0 - 2 * y1 + y2
        if den < 0:
            return y1 - 0.125 * (y2 - y0) ** 2 / den, i
    return y[i], i


def geometry(traj: Trajectory, col: Collision):
    """Overlap delta(t), unit normal n(t) from a to b, and relative velocity of a w.r.t. b."""
    x, v = traj.vector("x"), traj.vector("v")
    r = traj["radius"]
    if col.pair.wall:
        delta = r[:, 0] - x[:, 0, 2]
        n = np.tile([0.0, 0.0, -1.0], (len(delta), 1))
        vrel = v[:, 0]
    else:
        sep = x[:, 1] - x[:, 0]
        dist = np.linalg.norm(sep, axis=1)
        delta = r[:, 0] + r[:, 1] - dist
        n = sep / dist[:, None]
        vrel = v[:, 0] - v[:, 1]
    return delta, n, vrel


def kinetic_energy(traj: Trajectory, frame: int, mask=None) -> float:
    """Translational + rotational kinetic energy of the atoms (those in ``mask``) in one frame [J]."""
    m, r = traj["mass"][frame], traj["radius"][frame]
    v, w = traj.vector("v")[frame], traj.vector("omega")[frame]
    e = 0.5 * m * np.sum(v * v, axis=1) + 0.5 * INERTIA_FACTOR * m * r * r * np.sum(w * w, axis=1)
    return float(np.sum(e if mask is None else e[mask]))


def _non_finite_summary(traj: Trajectory, col: Collision):
    """The engine produced NaN or inf (seen with LIGGGHTS's thornton_ning): say so, keep no numbers."""
    bad = ~np.all(np.isfinite(np.stack([traj[c] for c in ("x", "z", "vx", "vz", "fx", "fz")], axis=-1)), axis=(1, 2))
    t_bad = float(traj.steps[np.argmax(bad)] * col.dt)
    keys = (
        "contact_time_s",
        "contact_start_s",
        "contact_end_s",
        "restitution",
        "max_overlap_m",
        "max_force_N",
        "max_tension_N",
        "plastic_overlap_m",
        "v_normal_in_mps",
        "v_normal_out_mps",
    )
    summary = dict.fromkeys(keys)
    summary.update(
        {
            "separated": False,
            "stuck": None,
            "yielded": None,
            "dt_s": col.dt,
            "hertz_contact_time_s": col.tau,
            "engine_failure": f"non-finite values in the dump from t = {t_bad:.6e} s",
            "energy": {"closure_rel": None},
        }
    )
    t = traj.steps * col.dt
    series = {
        "t_s": t,
        "overlap_m": np.zeros_like(t),
        "normal_force_N": np.zeros_like(t),
        "kinetic_J": np.zeros_like(t),
        "elastic_J": np.zeros_like(t),
        "plastic_J": np.zeros_like(t),
    }
    return summary, series


#: what each energy term of a summary is (``energy.definitions``), by whether the law is the thesis's
ENERGY_DEFINITIONS = {
    "plastic_J": "closed form at the measured delta_max: loading-unloading loop area of F_cn (eqs 4.9-4.16)",
    "adhesion_J": "closed form at the measured delta_max: net work of F_adh over approach and separation",
    "damping_J": "measured (stock laws): integral of F_n v_n dt over the contact",
    "friction_J": "measured: -integral of F_t . v_t dt",
    "normal_work_measured_J": "measured: integral of F_n v_n dt (all normal-force losses)",
    "loading_work_measured_J": "measured: integral of F_n d(delta) from first touch to delta_max",
    "unloading_work_measured_J": "measured: -integral of F_n d(delta) from delta_max to separation",
    "loop_measured_J": "measured: loading minus unloading work (= plastic + adhesion for the thesis law)",
    "loop_closed_form_J": "closed form: plastic_J + adhesion_J",
    "closure_J": "kinetic in + gravity work - kinetic out - plastic - adhesion - damping - friction",
}
ELASTIC_DEFINITION = {
    True: "closed form at the measured delta_max: (2/5) k(R_c) (delta_max - delta_p)^(5/2)",
    False: "measured: -integral of F_n v_n dt after delta_max",
}


def _forces(traj: Trajectory, col: Collision) -> dict:
    """The contact's time series: time, overlap, normal, relative velocity, the contact force on a
    (the total less gravity and the applied pull), its normal part (repulsive > 0) and tangential
    part, the approach speed (> 0) and the applied force."""
    t = traj.steps * col.dt
    delta, n, vrel = geometry(traj, col)
    m_a = traj["mass"][0, 0]
    applied = np.zeros((len(t), 3))
    applied[:, 2] -= col.gravity * m_a
    applied[:, 0] -= col.pull_rate * t
    f_a = traj.vector("f")[:, 0] - applied
    F_n = -np.sum(f_a * n, axis=1)
    return {
        "t": t,
        "delta": delta,
        "n": n,
        "vrel": vrel,
        "m_a": m_a,
        "applied": applied,
        "F_n": F_n,
        "f_t": f_a + F_n[:, None] * n,
        "v_n": np.sum(vrel * n, axis=1),
    }


def _episode(fs: dict, label: str) -> dict:
    """When the contact began and ended: its first touch, its last separation, and whether the bodies
    are apart and free at the end. An adhesive contact (the thesis law's neck, a JKR contact) holds on
    past touching with a tension, so the overlap's sign alone does not say the bond has broken: free
    is the normal force at most FREE_FORCE of the largest force of the run, the contact's or the
    applied pull's (of which the contact force is what is left after subtracting it)."""
    t, delta, F_n = fs["t"], fs["delta"], fs["F_n"]
    touching = delta > 0
    if not touching.any():
        raise RuntimeError(f"{label}: the bodies never touched")
    i_start = int(np.argmax(touching))
    ends = np.nonzero(touching[:-1] & ~touching[1:])[0]
    scale = max(float(np.max(np.abs(F_n))), float(np.max(np.abs(fs["applied"]))))
    separated = bool(len(ends) and not touching[-1] and abs(F_n[-1]) <= FREE_FORCE * scale)
    return {
        "touching": touching,
        "i_start": i_start,
        "t_start": _crossing(t, delta, i_start) if i_start > 0 else t[0],
        "ends": ends,
        "separated": separated,
        "t_end": _crossing(t, delta, ends[-1] + 1) if separated else None,
    }


def _plastic_overlap(fs: dict, ep: dict, col: Collision, i_max: int, F_adh: float, F_max: float):
    """The plastic overlap measured on the unloading branch: (F_cn)^(2/3) is linear in delta for a
    Hertzian unloading curve; its last 2-20 % extrapolated to F_cn = 0 (the thesis law only: a JKR
    law's net force is not Hertzian on unloading)."""
    t, delta = fs["t"], fs["delta"]
    F_cn = fs["F_n"] + F_adh
    after = np.arange(len(t)) > i_max
    sel = after & ep["touching"] & (F_cn > 0.02 * F_max) & (F_cn < 0.2 * F_max)
    if col.law == "gaebler" and sel.sum() >= 3:
        slope, icpt = np.polyfit(delta[sel], np.cbrt(F_cn[sel] ** 2), 1)
        return float(max(-icpt / slope, 0.0))
    return None


def _energy(traj: Trajectory, col: Collision, fs: dict, ep: dict, delta_max: float, i_max: int) -> dict:
    """The energy ledger [J]: the thesis law's terms in closed form at the measured delta_max, a stock
    law's measured; the measured work integrals of the first contact; the closure."""
    pair, t, n, F_n, v_n = col.pair, fs["t"], fs["n"], fs["F_n"], fs["v_n"]
    thesis = col.law == "gaebler"
    ke_in, ke_out = kinetic_energy(traj, 0), kinetic_energy(traj, -1)
    omega, radius = traj.vector("omega"), traj["radius"]
    v_contact = fs["vrel"] + np.cross(omega[:, 0], radius[:, 0][:, None] * n)
    if not pair.wall:
        v_contact = v_contact + np.cross(omega[:, 1], radius[:, 1][:, None] * n)
    v_t = v_contact - np.sum(v_contact * n, axis=1)[:, None] * n
    friction = float(-np.trapezoid(np.sum(fs["f_t"] * v_t, axis=1), t))
    normal_work = float(np.trapezoid(F_n * v_n, t))  # energy the normal force took out of the motion
    if thesis:
        plastic = theory.plastic_dissipation(pair, delta_max)
        adhesion = theory.adhesion_net_loss(pair, delta_max)
        elastic = theory.elastic_energy_at_max(pair, delta_max)
    else:  # stock laws: the work the normal force returns after the maximum overlap, measured
        plastic, adhesion = 0.0, 0.0
        back = np.arange(len(t)) >= i_max
        elastic = float(-np.trapezoid((F_n * v_n)[back], t[back]))
    damping = normal_work if not thesis else 0.0  # all of a stock law's loss
    # the measured work integrals of the net normal force over the first contact, on the overlap:
    # approach (delta rising to delta_max) and restitution (falling back to 0)
    ends = ep["ends"]
    first = slice(max(ep["i_start"] - 1, 0), (ends[0] + 2) if len(ends) else len(t))
    d1, F1 = np.clip(fs["delta"][first], 0.0, None), F_n[first]
    k_max = int(np.argmax(d1))
    w_load = float(np.trapezoid(F1[: k_max + 1], d1[: k_max + 1]))
    w_unload = float(-np.trapezoid(F1[k_max:], d1[k_max:]))
    gravity_work = float(col.gravity * fs["m_a"] * (traj["z"][0, 0] - traj["z"][-1, 0])) if pair.wall else 0.0
    closure = ke_in + gravity_work - ke_out - plastic - adhesion - damping - friction
    if col.pull_rate or not ep["separated"]:
        closure = None  # external work or a lasting contact: no collision ledger
    return {
        "kinetic_in_J": ke_in,
        "kinetic_out_J": ke_out,
        "gravity_work_J": gravity_work,
        "elastic_at_max_J": elastic,
        "plastic_J": plastic,
        "adhesion_J": adhesion,
        "damping_J": damping,
        "friction_J": friction,
        "normal_work_measured_J": normal_work,
        "loading_work_measured_J": w_load,
        "unloading_work_measured_J": w_unload,
        "loop_measured_J": w_load - w_unload,
        "loop_closed_form_J": plastic + adhesion if thesis else None,
        "closure_J": closure,
        "closure_rel": closure / ke_in if closure is not None and ke_in > 0 else None,
        "definitions": {"elastic_at_max_J": ELASTIC_DEFINITION[thesis], **ENERGY_DEFINITIONS},
    }


def analyse(traj: Trajectory, col: Collision):
    """Summary dict and time series of one collision dump (see module docstring)."""
    if not all(np.all(np.isfinite(traj[c])) for c in ("x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz")):
        return _non_finite_summary(traj, col)
    pair, law = col.pair, laws.law(col.law)
    fs = _forces(traj, col)
    t, delta, F_n, v_n = fs["t"], fs["delta"], fs["F_n"], fs["v_n"]
    ep = _episode(fs, f"{pair.label} at {col.v} m/s")
    separated = ep["separated"]
    delta_max, i_max = _peak(t, delta)
    F_max = float(np.max(F_n))
    # yield as the law's own criterion decides it (None: a law whose contacts cannot yield)
    d_el = law.yield_overlap(pair)
    _, R_c, _ = theory.unloading_state(pair, delta_max)
    F_adh = theory.adhesion_force(pair, R_c) if col.law == "gaebler" else 0.0
    v_in, v_out = float(v_n[0]), float(v_n[-1])
    summary = {
        "contact_time_s": (ep["t_end"] - ep["t_start"]) if separated else None,
        "contact_start_s": float(ep["t_start"]),
        "contact_end_s": ep["t_end"],
        "separated": separated,
        "stuck": not separated,
        "restitution": (-v_out / v_in) if separated and v_in > 0 else None,
        "max_overlap_m": float(delta_max),
        "max_force_N": F_max,
        "max_tension_N": float(max(0.0, -np.min(F_n[ep["touching"]]))),
        "plastic_overlap_m": _plastic_overlap(fs, ep, col, i_max, F_adh, F_max),
        "plastic_overlap_theory_m": law.plastic_overlap_theory(pair, delta_max),
        "yielded": bool(delta_max > d_el) if d_el is not None else None,
        "elastic_limit_overlap_m": d_el,
        "dt_s": col.dt,
        "hertz_contact_time_s": col.tau,
        "hertz_max_overlap_m": theory.hertz_max_overlap(pair, col.v) if col.v > 0 else None,
        "v_normal_in_mps": v_in,
        "v_normal_out_mps": v_out,
        # the normal force at the end: 0 once the contact has broken (an adhesive neck holds on past
        # touching, so "separated", the overlap's sign, alone does not say the bodies are free)
        "normal_force_end_N": float(F_n[-1]),
        "energy": _energy(traj, col, fs, ep, delta_max, i_max),
    }
    if col.law == "gaebler":
        el, pl = theory.energy_history(pair, delta)
    else:  # stock laws: the Hertz spring of the same E*, R* (hooke's is linear: an indication only)
        el, pl = 0.4 * theory.hertz_k(pair) * np.clip(delta, 0, None) ** 2.5, np.zeros_like(delta)
    ke = 0.5 * np.sum(traj["mass"] * np.sum(traj.vector("v") ** 2, axis=2), axis=1)
    series = {"t_s": t, "overlap_m": delta, "normal_force_N": F_n, "kinetic_J": ke, "elastic_J": el, "plastic_J": pl}
    return summary, series
