"""Single collisions: the plan of a run and launching it.

A collision is two spheres (``liggghts_inputs/in.two_spheres``: sphere a moves
at ``v`` onto sphere b at rest) or a sphere and the plane wall z = 0
(``in.sphere_wall``). The time step is ``dt_fraction`` of the pair's Hertz
contact time at the impact speed (eq 4.4). :func:`simulate` runs it into a run
directory (``dump.collision.gz``, the log, ``run.json``); the summary (contact
time, restitution, energies) is the analysis side's: :mod:`postprocess.collision`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from liggghts_inputs.engine.includes import (
    HOOKE_CHARACTERISTIC_VELOCITY,
    N_TYPES,
    materials_include,
    restitution_matrix,
)
from liggghts_inputs.engine.launch import run_deck
from liggghts_inputs.engine.provenance import provenance
from liggghts_inputs.physics import laws, theory
from liggghts_inputs.physics.materials import InputError, Pair

#: contact laws the decks can run: the thesis law and LIGGGHTS's stock ones (the registry, liggghts_inputs.physics.laws)
LAWS = laws.NAMES
#: laws that take a coefficient of restitution (thornton_ning for its tangential damping only)
STOCK_LAWS = laws.STOCK
#: the time step must resolve the contact: dt <= MAX_DT_FRACTION * tau (eq 4.4)
MAX_DT_FRACTION = 0.05
#: surface gap at the start, in time steps of approach;
START_GAP_STEPS = 5.5  # half a step off, so no step lands on the first touch
#: simulated time after the gap is closed, in Hertz contact times
RUN_CONTACT_TIMES = 3.0


#: the thesis law's tangential models (laws/gaebler.in ${tangential}): the thesis's kinetic Coulomb
#: friction (eq 4.18, custom_contact/) and LIGGGHTS's stock Coulomb friction with sticking
TANGENTIALS = ("kinetic_coulomb", "history")


def check_tangential(tangential: str) -> None:
    if tangential not in TANGENTIALS:
        raise InputError(f"tangential {tangential!r}: known are {', '.join(TANGENTIALS)}")


def check_neck_ratio(ratio, where: str) -> float:
    """A sintered neck's X/D (neck diameter over particle diameter, thesis 3.1.4): in (0, 1)."""
    if isinstance(ratio, bool) or not isinstance(ratio, (int, float)) or not 0.0 < ratio < 1.0:
        raise InputError(
            f"{where}: neck ratio X/D = {ratio!r} must lie in (0, 1) (neck diameter over particle diameter)"
        )
    return float(ratio)


def history_values(law: str, tangential: str, rolling: bool = False) -> int:
    """How many values a contact's history holds in the engine (what compute pair/gran/local's
    ``history`` lists, before its ``delta``): gaebler's four (delta_max, delta_p, R_c, the neck
    offset), three of `tangential history`'s shear and three of the epsd2 rolling torque; the stock
    laws' `tangential history` three after their normal model's (hertz, hooke: none; thornton_ning,
    as custom_contact/patches/0005 rewrote it: four, the largest overlap, the detached flag and two
    LIGGGHTS keeps for others)."""
    normal = laws.law(law).normal_history
    if law == "gaebler":
        return normal + (3 if tangential == "history" else 0) + (3 if rolling else 0)
    return normal + 3  # (a stock law's deck always takes `tangential history`)


def check_rolling(law: str, tangential: str, spin: bool, materials, where: str) -> None:
    """Rolling resistance (a material's mu_r > 0) exists only where it can act: with the thesis law
    and its sticking friction (the one combination custom_contact/style_contact_model.whitelist
    compiles: epsd2's spring is k_t R*^2, k_t the law's 8 G* a) and with spin (a torque on spheres
    that do not rotate does nothing)."""
    names = [m.name for m in materials if m.mu_r > 0]
    if not names:
        return
    what = f"{where}: rolling friction (mu_r > 0 of {', '.join(sorted(set(names)))})"
    if law != "gaebler":
        raise InputError(f"{what} is compiled for the thesis law (gaebler) only, not {law!r}")
    if tangential != "history":
        raise InputError(f"{what} needs tangential: history (LIGGGHTS's epsd2 rides on its sticking friction)")
    if not spin:
        raise InputError(f"{what} needs spin: true (a rolling torque on spheres that do not rotate does nothing)")


def tangential_variables(law: str, tangential: str) -> dict:
    """The deck variable of the thesis law's tangential model, laws/gaebler.in's ``sticking`` (1:
    history); stock laws bring their own."""
    return {"sticking": int(tangential == "history")} if law == "gaebler" else {}


# long: a collision's checks, its deck variables and its record, each short, from one set of fields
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
    tangential : str    the thesis law's friction: 'kinetic_coulomb' (eq 4.18) or 'history'
                        (LIGGGHTS's Coulomb friction with sticking); the stock laws have 'history'
    neck : float        thesis law, sphere-sphere: > 0 starts the spheres joined by a sintered neck
                        of this X/D (:func:`liggghts_inputs.physics.theory.neck_state`; give a gap < 0)
    wy : float          sphere-wall, spin: the sphere's initial spin about y [rad/s] (rolling tests)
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
    tangential: str = "kinetic_coulomb"
    neck: float = 0.0
    wy: float = 0.0

    def __post_init__(self):
        if self.law not in LAWS:
            raise InputError(f"law {self.law!r}: unknown contact law (known: {', '.join(LAWS)})")
        check_tangential(self.tangential)
        check_rolling(self.law, self.tangential, self.spin, [self.pair.a, self.pair.b], f"collision {self.pair.label}")
        if self.wy and not (self.pair.wall and self.spin):
            raise InputError(f"wy = {self.wy} rad/s: an initial spin needs the sphere-wall deck and spin")
        if not (isinstance(self.v, (int, float)) and math.isfinite(self.v)):
            raise InputError(f"impact speed v = {self.v!r}: not a number")
        if self.dt_override is None and not self.v > 0:
            raise InputError(f"impact speed v = {self.v} m/s: must be > 0")
        if not self.dt_fraction > 0:
            raise InputError(f"dt_fraction = {self.dt_fraction}: must be > 0")
        if self.dt_fraction > MAX_DT_FRACTION:
            raise InputError(
                f"dt_fraction = {self.dt_fraction}: the time step would exceed "
                f"{MAX_DT_FRACTION} (a twentieth) of the Hertz contact time (eq 4.4)"
            )
        restitution_matrix(self.restitution, N_TYPES)  # each in (0, 1]
        if self.gravity and not self.pair.wall:
            raise InputError("gravity is only supported by the sphere-wall deck")
        if self.pull_rate and self.pair.wall:
            raise InputError("pull_rate is only supported by the sphere-sphere deck")
        if not self.characteristic_velocity > 0:
            raise InputError(f"hooke_characteristic_velocity = {self.characteristic_velocity}: must be > 0")
        if self.neck:
            check_neck_ratio(self.neck, "neck")
            if self.law != "gaebler" or self.pair.wall:
                raise InputError(
                    f"neck = {self.neck}: a sintered neck needs the thesis law (gaebler) between two spheres"
                )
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
        var = {
            "law": self.law,
            "materials": "{run}/materials.in",
            "d1": repr(a.d),
            "rho1": repr(a.rho),
            "v": repr(float(self.v)),
            "vt": repr(float(self.vt)),
            "dt": repr(self.dt),
            "tend": repr(tend),
            "gap": repr(float(gap)),
            "spin": int(self.spin),
        }
        if self.wy:
            var["wy"] = repr(float(self.wy))
        var.update(tangential_variables(self.law, self.tangential))
        if self.pair.wall:
            var["g"] = repr(float(self.gravity))
        else:
            var.update(
                {
                    "d2": repr(self.pair.b.d),
                    "rho2": repr(self.pair.b.rho),
                    "pull_rate": repr(float(self.pull_rate)),
                    "neck": repr(float(self.neck)),
                }
            )
        return var

    def parameters(self) -> dict:
        return {
            "law": self.law,
            "bodies": "sphere-wall" if self.pair.wall else "sphere-sphere",
            "pair": self.pair.label,
            "material_a": self.pair.a.as_dict(),
            "material_b": self.pair.b.as_dict(),
            "v_mps": self.v,
            "vt_mps": self.vt,
            "spin": self.spin,
            "dt_fraction": self.dt_fraction,
            "mu": self.pair.mu,
            "stock_restitution": self.restitution,
            "gravity_mps2": self.gravity,
            "pull_rate_Nps": self.pull_rate,
            "hooke_characteristic_velocity_mps": self.characteristic_velocity,
            "neck_ratio": self.neck,
            **({"initial_spin_y_radps": self.wy} if self.wy else {}),
            "deck_variables": self.variables(),
        }


def simulate(col: Collision, dest: Path, job_log: Path | None = None) -> Path:
    """Run ``col`` into the run directory ``dest``; returns it.

    ``run.json`` holds the plan (:meth:`Collision.parameters`), the provenance and, in
    ``engine.restitution``, the normal coefficient of restitution the deck itself printed at the
    end of the run (head on, no gravity: what calibrates the stock laws, :mod:`liggghts_inputs.config`).
    """
    mats = materials_include(col.types(), col.friction_matrix(), col.restitution, col.characteristic_velocity)
    prov = provenance(col.deck, [f"laws/{col.law}.in"] + ([] if col.pair.wall else ["sinter.in"]), materials=mats)

    def finish(work: Path) -> dict:
        printed = work / "restitution.txt"  # not printed at rest (v = 0)
        return {"restitution": float(printed.read_text().split()[0]) if printed.exists() else None}

    return run_deck(
        col.deck,
        col.variables(),
        {"materials.in": mats},
        Path(dest),
        record={
            "kind": "collision",
            "parameters": col.parameters(),
            "provenance": prov,
            "dt_s": col.dt,
            "hertz_contact_time_s": col.tau,
        },
        finish=finish,
        job_log=job_log,
    )
