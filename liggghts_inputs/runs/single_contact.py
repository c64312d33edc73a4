"""The single contact of the fouling study: where the theory of one contact says an incident sticks.

One incident of each batch (its mean diameter) hits, head on and without gravity, the plate (the
sphere-wall deck) or one free bed particle (the bed batch's mean diameter; the two-sphere deck), under
each law compared (the thesis law ``gaebler`` and ``thornton_ning``), with the fouling study's materials.
For each of these 2 x batches x 2 contacts:

- the critical sticking velocity v_s, located with the engine by bisection of "the bodies part"
  between speeds that bracket it, to ``REL`` of the speed (:func:`locate`);
- the same from the law integrated as an ODE (:func:`ode_sticking_velocity`, by bisection of
  ``theory.restitution_by_integration`` or ``theory.thornton_ning_restitution``), and for
  thornton_ning Thornton & Ning's (1998) closed form for elastic adhesive spheres,
  ``theory.sticking_velocity_jkr`` (it holds where the contact does not yield before it sticks);
- e(v) on a log grid from half the ODE's v_s to the regime maps' highest speed, the engine's beside the
  ODE's, with the yield velocity (the speed at which the contact starts to yield, eq 4.20) marked.

The thesis law has no closed form for v_s: its adhesion yields a micron contact at rest already (docs/
fouling.md), so its sticking is a plastic loss; the ODE is the reference. Every engine run keeps its
run directory and summary (``results/fouling/single_contact/{law}/{batch}-{contact}/``).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.runs.collision import Collision

LAWS_COMPARED = ("gaebler", "thornton_ning")
CONTACTS = ("plate", "particle")
#: the engine's bisection stops when its bracket is this narrow, relative to the speed
REL = 0.01
#: engine collisions: time step in Hertz contact times at the speed max(v, V_DT_FLOOR) [m/s], and the
#: simulated time in contact times at the impact speed
DT_FRACTION = 0.01
V_DT_FLOOR = 0.01
T_END_CONTACT_TIMES = 200.0
#: the engine's bracket of v_s is searched down to this fraction of the ODE's v_s (then: not found)
SEARCH_DOWN = 0.01
#: points of the e(v) grid
GRID_POINTS = 12
#: thornton_ning's plate: a sphere this many incident diameters across (R* within 0.1 % of the wall's)
PLATE_SPHERE = 1000.0


def pair(study, batch: str, contact: str, law: str = "gaebler") -> Pair:
    """The incident of ``batch`` (its mean diameter) and the plate or a bed particle of the bed batch's
    mean diameter, in the fouling study ``study`` (:class:`liggghts_inputs.studies.fouling.Study`). Under
    thornton_ning the plate is a sphere of PLATE_SPHERE incident diameters of the plate's material:
    LIGGGHTS's wall contact ends at zero overlap (fix wall/gran), so a JKR neck cannot form against a
    wall and the snap-in's work is never given back (the engine's e exceeds 1 at low speeds)."""
    if contact not in CONTACTS:
        raise InputError(f"single contact {contact!r}: one of {', '.join(CONTACTS)}")
    inc = study.incident(study.batch(batch).mean)
    if contact == "plate":
        if law == "thornton_ning":
            return Pair(inc, dataclasses.replace(study.bottom, d=PLATE_SPHERE * inc.d))
        return Pair(inc, study.bottom, wall=True)
    bed = dataclasses.replace(study.material, d=study.batch(study.f["bed_batch"]).mean)
    return Pair(inc, bed)


def ode_restitution(law: str, p: Pair, v: float) -> float:
    if law == "gaebler":
        return theory.restitution_by_integration(p, v)["restitution"]
    if law == "thornton_ning":
        return theory.thornton_ning_restitution(p, v)
    raise InputError(f"single contact: law {law!r} has no ODE here (known: {', '.join(LAWS_COMPARED)})")


class NoBracket(ValueError):
    """No speed bracket of the sticking velocity was found (the engine's collisions part, or stick, throughout)."""


def _bisect(bounces, lo: float, hi: float, rel: float) -> tuple[float, float]:
    """Narrow [lo, hi] (``bounces(lo)`` false, ``bounces(hi)`` true) in log speed to hi / lo <= 1 + rel."""
    while hi / lo > 1.0 + rel:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if bounces(mid) else (mid, hi)
    return lo, hi


def _bracket(bounces, guess: float, lo_limit: float = 0.0, hi_limit: float = 10.0) -> tuple[float, float]:
    """Speeds lo < hi around ``guess`` with bounces(lo) false and bounces(hi) true (widening by 2)."""
    lo, hi = guess / 1.5, guess * 1.5
    while bounces(lo):
        hi, lo = lo, lo / 2.0
        if lo < lo_limit:
            raise NoBracket(f"the bodies part at every speed down to {lo_limit:.3g} m/s")
    while not bounces(hi):
        lo, hi = hi, hi * 2.0
        if hi > hi_limit:
            raise NoBracket(f"the bodies stick at every speed up to {hi_limit:.3g} m/s")
    return lo, hi


def ode_sticking_velocity(law: str, p: Pair, rel: float = 1e-4) -> float:
    """The ODE's critical sticking velocity [m/s]: the geometric middle of a bracket narrowed to ``rel``."""
    bounces = lambda v: ode_restitution(law, p, v) > 0.0  # noqa: E731
    guess = theory.sticking_velocity_jkr(p) if p.Gamma > 0 else 1e-3
    lo, hi = _bisect(bounces, *_bracket(bounces, guess, lo_limit=1e-12), rel)
    return math.sqrt(lo * hi)


def collision(law: str, p: Pair, v: float) -> Collision:
    """A head-on collision at ``v``: a time step of DT_FRACTION of the Hertz contact time at
    max(v, V_DT_FLOOR) (adhesion accelerates a slow incident to about V_DT_FLOOR in contact), run for
    T_END_CONTACT_TIMES contact times at v."""
    dt = DT_FRACTION * theory.hertz_contact_time(p, max(v, V_DT_FLOOR))
    return Collision(
        law, p, v, restitution=0.9, dt_override=dt, tend=T_END_CONTACT_TIMES * theory.hertz_contact_time(p, v)
    )


def grid(v_s: float, v_max: float, points: int = GRID_POINTS) -> list[float]:
    """The e(v) speeds: ``points`` log-spaced from v_s / 2 to v_max."""
    return [float(v) for v in np.geomspace(0.5 * v_s, v_max, points)]


def locate(
    law: str,
    p: Pair,
    contact: str,
    dest: Path,
    v_max: float,
    simulate,
    summarise,
    rel: float = REL,
    points: int = GRID_POINTS,
) -> dict:
    """Run the engine's collisions of ``law`` for ``p`` into ``dest``/v{v}/ (``simulate(col, run_dir)``
    runs one, ``summarise(col, run_dir)`` returns its summary): bisection of v_s from the ODE's value
    to ``rel``, then the e(v) grid. Returns the single contact's summary (without writing it)."""
    dest = Path(dest)
    runs = {}

    def restitution(v: float):
        key = f"{v:.6g}"
        if key not in runs:
            col = collision(law, p, float(key))
            s = summarise(col, simulate(col, dest / f"v{key}" / "run"))
            # free: apart, moving apart and without force (an adhesive neck pulls past touching)
            free = bool(s["separated"] and s["normal_force_end_N"] == 0.0 and (s["restitution"] or 0.0) > 0.0)
            runs[key] = {"v_mps": float(key), "restitution": s["restitution"] if free else 0.0, "run": f"v{key}"}
        return runs[key]["restitution"]

    v_ode = ode_sticking_velocity(law, p)
    try:
        bounces = lambda v: bool(restitution(v))  # noqa: E731
        lo, hi = _bisect(bounces, *_bracket(bounces, v_ode, lo_limit=SEARCH_DOWN * v_ode), rel)
        not_found = None
    except NoBracket as err:
        lo = hi = None
        not_found = str(err)
    for v in grid(v_ode, v_max, points):
        restitution(v)
    closed = theory.sticking_velocity_jkr(p) if law == "thornton_ning" else None
    v_y = theory.limiting_elastic_velocity(p)
    return {
        "law": law,
        "contact": contact,
        "plate_as": ("wall" if p.wall else f"a sphere of {PLATE_SPHERE:g} incident diameters")
        if contact == "plate"
        else None,
        "incident_diameter_m": p.a.d,
        "target_diameter_m": None if contact == "plate" else p.b.d,
        "sticking_velocity_engine_mps": math.sqrt(lo * hi) if lo else None,
        "sticking_velocity_engine_bracket_mps": [lo, hi],
        "sticking_velocity_engine_not_found": not_found,
        "sticking_velocity_ode_mps": v_ode,
        "sticking_velocity_closed_form_mps": closed,
        "closed_form": "Thornton & Ning (1998): elastic JKR spheres, v_s = sqrt(2 W_s / m*)" if closed else None,
        "yield_velocity_mps": v_y,
        "sticks_below_yield": v_ode < v_y,
        "runs": sorted(runs.values(), key=lambda r: r["v_mps"]),
        "ode": [{"v_mps": v, "restitution": ode_restitution(law, p, v)} for v in grid(v_ode, v_max, points)],
        "bisection_rel": rel,
    }
