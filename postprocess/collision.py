"""Single collisions: plan a run, run it with LIGGGHTS, and summarise the dump.

A collision is two spheres (``liggghts_inputs/in.two_spheres``: sphere a moves
at ``v`` onto sphere b at rest) or a sphere and the plane wall z = 0
(``in.sphere_wall``). The time step is ``dt_fraction`` of the pair's Hertz
contact time at the impact speed (eq 4.4). The summary holds what the issue
asks for (contact time, normal restitution, maximal overlap and force,
plastic overlap, yield, time step, an energy ledger) and provenance.

Contact start and end are the zero crossings of the overlap, interpolated
linearly between the two steps around each crossing.
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import theory
from .dump import Trajectory, read_dump
from .engine import HOOKE_CHARACTERISTIC_VELOCITY, N_TYPES, materials_include, restitution_matrix, run_deck
from .materials import InputError, Pair
from .provenance import provenance

#: contact laws the decks can run: the thesis law and LIGGGHTS's stock ones
LAWS = ("gaebler", "hertz", "hooke", "thornton_ning")
#: laws that take a coefficient of restitution (thornton_ning for its tangential damping only)
STOCK_LAWS = ("hertz", "hooke", "thornton_ning")
#: the time step must resolve the contact: dt <= MAX_DT_FRACTION * tau (eq 4.4)
MAX_DT_FRACTION = 0.05
#: surface gap at the start, in time steps of approach;
START_GAP_STEPS = 5.5  # half a step off, so no step lands on the first touch
#: simulated time after the gap is closed, in Hertz contact times
RUN_CONTACT_TIMES = 3.0
#: solid sphere: I = (2/5) m r^2
INERTIA_FACTOR = 0.4


@dataclass(frozen=True)
class Collision:
    """One collision to run.

    Parameters
    ----------
    law : str           'gaebler' (thesis law) or 'hertz' (stock)
    pair : Pair         bodies; ``pair.wall`` selects the wall deck
    v : float           normal impact speed [m/s]
    vt : float          tangential speed of sphere a [m/s]
    spin : bool         integrate rotation
    dt_fraction : float time step / Hertz contact time
    restitution : float or matrix  coefficient of restitution given to stock laws (one number, or
                        one per pair of atom types 1..3)
    gravity : float     gravity along -z [m/s^2] (wall deck only)
    gap : float | None  start gap [m] (negative: overlap); default 5 steps of approach
    tend : float | None simulated time [s]; default gap time + 3 Hertz contact times
    dt : float | None   time step [s] instead of dt_fraction * tau (tests of resting contacts)
    pull_rate : float   sphere-sphere only: pull the spheres apart with forces -F, +F,
                        F = pull_rate * t [N/s]
    characteristic_velocity : float  stock hooke's stiffness is the Hertz stiffness of the pair at
                        this speed (LIGGGHTS's characteristicVelocity) [m/s]
    """

    law: str
    pair: Pair
    v: float
    vt: float = 0.0
    spin: bool = False
    dt_fraction: float = 0.002
    restitution: float | tuple = 1.0
    gravity: float = 0.0
    gap: float | None = None
    tend: float | None = None
    dt_override: float | None = None
    pull_rate: float = 0.0
    characteristic_velocity: float = HOOKE_CHARACTERISTIC_VELOCITY

    def __post_init__(self):
        if self.law not in LAWS:
            raise InputError(f"law {self.law!r}: unknown contact law (known: {', '.join(LAWS)})")
        if not (isinstance(self.v, (int, float)) and math.isfinite(self.v)):
            raise InputError(f"impact speed v = {self.v!r}: not a number")
        if self.dt_override is None and not self.v > 0:
            raise InputError(f"impact speed v = {self.v} m/s: must be > 0")
        if not self.dt_fraction > 0:
            raise InputError(f"dt_fraction = {self.dt_fraction}: must be > 0")
        if self.dt_fraction > MAX_DT_FRACTION:
            raise InputError(f"dt_fraction = {self.dt_fraction}: the time step would exceed "
                             f"{MAX_DT_FRACTION} (a twentieth) of the Hertz contact time (eq 4.4)")
        restitution_matrix(self.restitution, N_TYPES)  # each in (0, 1]
        if self.gravity and not self.pair.wall:
            raise InputError("gravity is only supported by the sphere-wall deck")
        if self.pull_rate and self.pair.wall:
            raise InputError("pull_rate is only supported by the sphere-sphere deck")
        if not self.characteristic_velocity > 0:
            raise InputError(f"hooke_characteristic_velocity = {self.characteristic_velocity}: must be > 0")
        if self.dt_override is not None and not self.dt_override > 0:
            raise InputError(f"dt = {self.dt_override} s: must be > 0")

    @property
    def deck(self) -> str:
        return "in.sphere_wall" if self.pair.wall else "in.two_spheres"

    @property
    def tau(self) -> float:
        """Hertz contact time at the impact speed (eq 4.4) [s]; None at rest."""
        return theory.hertz_contact_time(self.pair, self.v) if self.v > 0 else None

    @property
    def dt(self) -> float:
        return self.dt_override if self.dt_override is not None else self.dt_fraction * self.tau

    def types(self):
        """Materials of atom types 1 (sphere a), 2 (sphere b) and 3 (wall)."""
        a, b = self.pair.a, self.pair.b
        return [a, b, b] if not self.pair.wall else [a, a, b]

    def friction_matrix(self):
        mu = self.pair.mu
        return [[mu] * N_TYPES for _ in range(N_TYPES)]

    def variables(self) -> dict:
        gap = self.gap if self.gap is not None else START_GAP_STEPS * self.dt * self.v
        if self.tend is None and self.tau is None:
            raise InputError("a collision at rest needs an explicit tend")
        tend = self.tend if self.tend is not None else max(gap, 0.0) / self.v + RUN_CONTACT_TIMES * self.tau
        a = self.pair.a
        var = {"law": self.law, "materials": "{run}/materials.in", "d1": repr(a.d), "rho1": repr(a.rho),
               "v": repr(float(self.v)), "vt": repr(float(self.vt)), "dt": repr(self.dt),
               "tend": repr(tend), "gap": repr(gap), "spin": int(self.spin)}
        if self.pair.wall:
            var["g"] = repr(float(self.gravity))
        else:
            var.update({"d2": repr(self.pair.b.d), "rho2": repr(self.pair.b.rho),
                        "pull_rate": repr(float(self.pull_rate))})
        return var

    def parameters(self) -> dict:
        return {"law": self.law, "bodies": "sphere-wall" if self.pair.wall else "sphere-sphere",
                "pair": self.pair.label, "material_a": self.pair.a.as_dict(),
                "material_b": self.pair.b.as_dict(), "v_mps": self.v, "vt_mps": self.vt,
                "spin": self.spin, "dt_fraction": self.dt_fraction, "mu": self.pair.mu,
                "stock_restitution": self.restitution, "gravity_mps2": self.gravity,
                "pull_rate_Nps": self.pull_rate, "hooke_characteristic_velocity_mps": self.characteristic_velocity,
                "deck_variables": self.variables()}


def run(col: Collision, dest: Path) -> dict:
    """Run ``col`` into directory ``dest`` (dump, log, summary.json, timeseries.csv)."""
    mats = materials_include(col.types(), col.friction_matrix(), col.restitution, col.characteristic_velocity)
    out = run_deck(col.deck, col.variables(), {"materials.in": mats}, Path(dest))
    traj = read_dump(out / "dump.collision")
    summary, series = analyse(traj, col)
    summary["provenance"] = provenance(col.deck, [f"laws/{col.law}.in"])
    summary["provenance"]["materials_include_sha256"] = hashlib.sha256(mats.encode()).hexdigest()
    series_path = out / "timeseries.csv"
    np.savetxt(series_path, np.column_stack([series[k] for k in series]), delimiter=",",
               header=",".join(series), comments="", fmt="%.10e")
    (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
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
    keys = ("contact_time_s", "contact_start_s", "contact_end_s", "restitution", "max_overlap_m", "max_force_N",
            "max_tension_N", "plastic_overlap_m", "v_normal_in_mps", "v_normal_out_mps")
    summary = {k: None for k in keys}
    summary.update({"separated": False, "yielded": False, "dt_s": col.dt, "hertz_contact_time_s": col.tau,
                    "engine_failure": f"non-finite values in the dump from t = {t_bad:.6e} s",
                    "energy": {"closure_rel": None}, "parameters": col.parameters()})
    t = traj.steps * col.dt
    series = {"t_s": t, "overlap_m": np.zeros_like(t), "normal_force_N": np.zeros_like(t),
              "kinetic_J": np.zeros_like(t), "elastic_J": np.zeros_like(t), "plastic_J": np.zeros_like(t)}
    return summary, series


def analyse(traj: Trajectory, col: Collision):
    """Summary dict and time series of one collision dump (see module docstring)."""
    if not all(np.all(np.isfinite(traj[c])) for c in ("x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz")):
        return _non_finite_summary(traj, col)
    pair = col.pair
    t = traj.steps * col.dt
    delta, n, vrel = geometry(traj, col)
    m_a = traj["mass"][0, 0]
    # contact force on a: the total less gravity and the applied pull
    applied = np.zeros((len(t), 3))
    applied[:, 2] -= col.gravity * m_a
    applied[:, 0] -= col.pull_rate * t
    f_a = traj.vector("f")[:, 0] - applied
    F_n = -np.sum(f_a * n, axis=1)            # normal force, repulsive > 0
    f_t = f_a + F_n[:, None] * n               # tangential part of the force on a
    v_n = np.sum(vrel * n, axis=1)             # approach speed > 0

    touching = delta > 0
    if not touching.any():
        raise RuntimeError(f"{pair.label} at {col.v} m/s: the bodies never touched")
    i_start = int(np.argmax(touching))
    t_start = _crossing(t, delta, i_start) if i_start > 0 else t[0]
    ends = np.nonzero(touching[:-1] & ~touching[1:])[0]
    separated = bool(len(ends)) and not touching[-1]
    t_end = _crossing(t, delta, ends[-1] + 1) if separated else None

    delta_max, i_max = _peak(t, delta)
    F_max = float(np.max(F_n))
    d_el = theory.elastic_limit_overlap(pair)
    yielded = bool(delta_max > d_el) if col.law == "gaebler" else False
    _, R_c, delta_p_theory = theory.unloading_state(pair, delta_max)
    F_adh = theory.adhesion_force(pair, R_c) if col.law == "gaebler" else 0.0

    # plastic overlap measured on the unloading branch: (F_cn)^(2/3) is linear in delta
    # for a Hertzian unloading curve; extrapolate its last 2-20 % to F_cn = 0
    F_cn = F_n + F_adh
    after = np.arange(len(t)) > i_max
    sel = after & touching & (F_cn > 0.02 * F_max) & (F_cn < 0.2 * F_max)
    if sel.sum() >= 3:
        slope, icpt = np.polyfit(delta[sel], np.cbrt(F_cn[sel] ** 2), 1)
        delta_p = float(max(-icpt / slope, 0.0))
    else:
        delta_p = None

    # energy ledger [J]
    ke_in, ke_out = kinetic_energy(traj, 0), kinetic_energy(traj, -1)
    omega = traj.vector("omega")
    if pair.wall:
        v_contact = vrel + np.cross(omega[:, 0], (traj["radius"][:, 0])[:, None] * n)
    else:
        v_contact = vrel + np.cross(omega[:, 0], (traj["radius"][:, 0])[:, None] * n) \
            + np.cross(omega[:, 1], (traj["radius"][:, 1])[:, None] * n)
    v_t = v_contact - np.sum(v_contact * n, axis=1)[:, None] * n
    friction = float(-np.trapezoid(np.sum(f_t * v_t, axis=1), t))
    normal_work = float(np.trapezoid(F_n * v_n, t))   # energy the normal force took out of the motion
    if col.law == "gaebler":
        plastic = theory.plastic_dissipation(pair, delta_max)
        adhesion = theory.adhesion_net_loss(pair, delta_max)
        elastic = theory.elastic_energy_at_max(pair, delta_max)
    else:  # stock laws: the work the normal force returns after the maximum overlap, measured
        plastic, adhesion = 0.0, 0.0
        back = np.arange(len(t)) >= i_max
        elastic = float(-np.trapezoid((F_n * v_n)[back], t[back]))
    damping = normal_work if col.law != "gaebler" else 0.0  # all of a stock law's loss
    # the measured work integrals of the net normal force over the first contact, on the overlap:
    # approach (delta rising to delta_max) and restitution (falling back to 0)
    first = slice(max(i_start - 1, 0), (ends[0] + 2) if len(ends) else len(t))
    d1, F1 = np.clip(delta[first], 0.0, None), F_n[first]
    k_max = int(np.argmax(d1))
    w_load = float(np.trapezoid(F1[:k_max + 1], d1[:k_max + 1]))
    w_unload = float(-np.trapezoid(F1[k_max:], d1[k_max:]))
    gravity_work = float(col.gravity * m_a * (traj["z"][0, 0] - traj["z"][-1, 0])) if pair.wall else 0.0
    closure = ke_in + gravity_work - ke_out - plastic - adhesion - damping - friction
    if col.pull_rate or not separated:
        closure = None  # external work or a lasting contact: no collision ledger
    v_in, v_out = float(v_n[0]), float(v_n[-1])

    summary = {
        "contact_time_s": (t_end - t_start) if separated else None,
        "contact_start_s": float(t_start),
        "contact_end_s": t_end,
        "separated": separated,
        "restitution": (-v_out / v_in) if separated and v_in > 0 else None,
        "max_overlap_m": float(delta_max),
        "max_force_N": F_max,
        "max_tension_N": float(max(0.0, -np.min(F_n[touching]))),
        "plastic_overlap_m": delta_p,
        "plastic_overlap_theory_m": delta_p_theory if col.law == "gaebler" else 0.0,
        "yielded": yielded,
        "elastic_limit_overlap_m": d_el,
        "dt_s": col.dt,
        "hertz_contact_time_s": col.tau,
        "hertz_max_overlap_m": theory.hertz_max_overlap(pair, col.v) if col.v > 0 else None,
        "v_normal_in_mps": v_in,
        "v_normal_out_mps": v_out,
        "energy": {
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
            "loop_closed_form_J": plastic + adhesion if col.law == "gaebler" else None,
            "closure_J": closure,
            "closure_rel": closure / ke_in if closure is not None and ke_in > 0 else None,
            "definitions": {
                "elastic_at_max_J": ("closed form at the measured delta_max: (2/5) k(R_c) (delta_max - delta_p)^(5/2)"
                                     if col.law == "gaebler" else "measured: -integral of F_n v_n dt after delta_max"),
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
            },
        },
        "parameters": col.parameters(),
    }
    if col.law == "gaebler":
        el, pl = theory.energy_history(pair, delta)
    else:  # stock laws: the Hertz spring of the same E*, R* (hooke's is linear: an indication only)
        el, pl = 0.4 * theory.hertz_k(pair) * np.clip(delta, 0, None) ** 2.5, np.zeros_like(delta)
    ke = 0.5 * np.sum(traj["mass"] * np.sum(traj.vector("v") ** 2, axis=2), axis=1)
    series = {"t_s": t, "overlap_m": delta, "normal_force_N": F_n, "kinetic_J": ke,
              "elastic_J": el, "plastic_J": pl}
    return summary, series
