"""A particle hitting a bed: the plans of settling a bed and of each impact on it, and launching them.

Settling (``liggghts_inputs/in.bed_settle``): the bed is built on its lattice
(:mod:`liggghts_inputs.beds`), falls into its static equilibrium under gravity
with a temporary viscous drag (the thesis law has no damping of its own), the
drag is removed, an undamped stretch follows, and the bed is written as a
LIGGGHTS restart with its contact histories. The deck prints the residual
kinetic energy and the largest contact overlap; a bed whose overlap exceeds
``MAX_SETTLED_OVERLAP`` d has collapsed and no impact is run on it.

Impact (``in.bed_impact``): the incident particle starts just above its target
moving straight down. The run stops by itself once the incident particle has
been free of contact for ``t_free`` after its first contact (checked every
``t_check``). What the rebound velocity and the ratio are is the analysis
side's: :mod:`postprocess.impact`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from liggghts_inputs.beds import Bed, PouredBed
from liggghts_inputs.beds.surface import first_touch, settled_spheres
from liggghts_inputs.engine.includes import (
    HOOKE_CHARACTERISTIC_VELOCITY,
    materials_include,
    per_pair_line,
    restitution_matrix,
)
from liggghts_inputs.engine.launch import EngineFailure, read_record, record_only, run_deck, staged_restart
from liggghts_inputs.engine.provenance import provenance
from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Material, Pair, rolling_on
from liggghts_inputs.runs.collision import (
    LAWS,
    MAX_DT_FRACTION,
    check_rolling,
    check_tangential,
    history_values,
    tangential_variables,
)

GRAVITY = 9.81
#: how a lattice bed is prepared for its impacts (Settling.preparation)
PREPARATIONS = ("settled", "touching", "unsettled")
#: the load of the thesis law's Coulomb limit (Settling.friction_load): the net normal force of eq
#: 4.18, or the repulsive force alone (the engine property repulsiveFriction, materials_include)
FRICTION_LOADS = ("net", "repulsive")


def check_pour_mu(mu, where: str) -> float:
    """A poured bed's friction coefficient during the pour (Settling.pour_mu): a number >= 0."""
    if isinstance(mu, bool) or not isinstance(mu, (int, float)) or not (math.isfinite(mu) and mu >= 0):
        raise InputError(f"{where} = {mu!r}: the pour's friction coefficient must be >= 0")
    return float(mu)


#: what the velocity ratio is (Impact.rebound): after which separation, which component
REBOUND_SEPARATIONS = ("last", "first")
REBOUND_COMPONENTS = ("vertical", "speed")
#: a settled bed whose largest contact overlap exceeds this fraction of d has collapsed (particles
#: interpenetrating: seen with LIGGGHTS's thornton_ning); its impacts are not run
MAX_SETTLED_OVERLAP = 0.05
#: a settled bed is at rest: its kinetic energy below this fraction of N m g d (its weight lifted by
#: one diameter; the pipeline's beds settle to 1e-10 of it, a bed still falling into place is at 1e-2)
MAX_SETTLED_KINETIC_ENERGY = 1.0e-5
#: the press's log interval [steps], and its lid's start above the bed's highest point [mean
#: diameters] (Settling.press_include)
PRESS_LOG_STEPS = 100
PRESS_GAP = 0.01
#: start gap between incident and target surfaces, in steps of approach
START_GAP_STEPS = 5.5


#: the keys of a config's ``settle`` and ``pour`` sections that are :class:`Settling`'s fields, and
#: which (the thesis's ``beds`` and the fouling study name them alike; a pour's size classes and
#: insertion fraction are the bed's, a settle's rest_fraction the study's)
SETTLE_FIELDS = {k: k for k in ("dt", "damping_time", "t_settle", "t_check", "until_rest", "rest_every")}
POUR_FIELDS = {
    "fall_times": "pour_fall_times",
    "damping_fall_times": "pour_damping_fall_times",
    "gravity": "pour_gravity",
    "relax_fall_times": "pour_relax_fall_times",
    "relax_gravity": "pour_relax_gravity",
    "mu": "pour_mu",
}


def settling_from(law: str, bed: Bed, incident: Material, settle: dict, pour: dict, **fields) -> Settling:
    """The :class:`Settling` of ``bed`` that a config's ``settle`` and ``pour`` sections describe
    (:data:`SETTLE_FIELDS`, :data:`POUR_FIELDS`), with the study's own ``fields`` beside them: every
    study builds its settlings here."""
    given = {SETTLE_FIELDS[k]: v for k, v in settle.items() if k in SETTLE_FIELDS}
    given.update({POUR_FIELDS[k]: v for k, v in pour.items() if k in POUR_FIELDS})
    return Settling(law=law, bed=bed, incident=incident, **given, **fields)


def _materials(bed: Bed, incident: Material, mu_rule):
    """The bed decks' atom types (:meth:`Bed.atom_types`) and their friction matrix."""
    types = bed.atom_types(incident)
    return types, [[mu_rule(a, b) for b in types] for a in types]


# long: a settling's checks (a third of it), its deck variables and its record, from one set of fields
@dataclass(frozen=True)
class Settling:
    """Settling a bed for one law.

    Parameters
    ----------
    law : str, bed : Bed, incident : Material (parked above the bed, see in.bed_settle)
    dt : float        time step [s]
    damping_time : float  relaxation time m / c of the settling drag c [s]
    t_settle, t_check : float   damped and undamped durations [s]
    until_rest : float  > 0: the damped stage ends early, at the first check (every ``rest_every`` s)
                      at which the bed's kinetic energy is below this fraction of N m g d; t_settle
                      is then its longest duration (0: damped for t_settle)
    spin : bool; restitution : float or 4x4 matrix of atom-type pairs (stock laws)
    characteristic_velocity : float  stock hooke's characteristicVelocity [m/s]
    pour_fall_times : float  a poured bed's pour: its duration, in fall times sqrt(d/g) of one diameter
    pour_damping_fall_times : float  the pour's drag: relaxation time m / c in fall times (its
                      terminal speed g m / c is that many times sqrt(g d))
    pour_gravity : float  the pour's gravity [m/s^2] (its fall time is sqrt(d / pour_gravity)): a
                      micron bed is poured under a stronger gravity than the settling's, in fewer steps
    pour_relax_fall_times : float  after such a pour, this many of its fall times with the gravity lowered
                      geometrically to ``pour_relax_gravity`` (its contacts unload; 0: none)
    pour_relax_gravity : float  the gravity that stage ends at [m/s^2] (0: the settling's); above the
                      settling's, the contacts stay closed (a micron bed's under 9.81 m/s^2 open
                      at the 1e-12 m of thermal-like noise) and the settling's adhesion holds them
    pour_mu : float | None  a poured bed's friction coefficient during the pour, between every pair of
                      bodies (None: the materials'): the bed's porosity follows it
    tangential : str   the thesis law's friction: 'kinetic_coulomb' (eq 4.18) or 'history' (LIGGGHTS's
                      Coulomb friction with sticking)
    press_stress : float  > 0: after the damped stage, the bed is pressed under a flat lid over the
                      periodic cell to this consolidation stress [Pa] and released (a bed with a
                      history: :meth:`press_include`); 0: not pressed
    press_speed : float   the lid's largest speed [m/s] (LIGGGHTS's servo wall, vel_max)
    press_time : float    how long the servo holds the lid at the stress [s], its approach included
    press_relax : float   the damped stretch after the lid is lifted away [s]
    press_gain : float    the servo's proportional gain (its speed is press_speed times the gain times
                      the force's relative error)
    friction_load : str  the thesis law's Coulomb limit mu |F|: 'net' F = F_cn + F_adh (eq 4.18), or
                      'repulsive' F = F_cn (an adhesive contact at rest keeps friction; not the thesis)
    rest_energy : float  > 0: the bed is at rest if its kinetic energy is below this [J] (a micron bed,
                      held by adhesion over 1e3 times its weight, measures rest against its impacts' energy);
                      0: below MAX_SETTLED_KINETIC_ENERGY N m g d
    preparation : str  'settled' (under gravity, as above), 'touching' (the ideal lattice, just
                      touching, written as built: no gravity, no preload; its impacts run without
                      gravity too) or 'unsettled' (the lattice as built, its impacts under gravity)
    """

    law: str
    bed: Bed
    incident: Material
    dt: float = 1.0e-6
    damping_time: float = 1.5e-4
    t_settle: float = 0.01
    t_check: float = 0.005
    until_rest: float = 0.0
    rest_every: float = 0.005
    spin: bool = False
    restitution: float | tuple = 1.0
    characteristic_velocity: float = HOOKE_CHARACTERISTIC_VELOCITY
    pour_fall_times: float = 100.0
    pour_damping_fall_times: float = 0.5
    pour_gravity: float = GRAVITY
    pour_relax_fall_times: float = 0.0
    pour_relax_gravity: float = 0.0
    pour_mu: float | None = None
    rest_energy: float = 0.0
    friction_load: str = "net"
    preparation: str = "settled"
    tangential: str = "kinetic_coulomb"
    press_stress: float = 0.0
    press_speed: float = 0.0
    press_time: float = 0.0
    press_relax: float = 0.0
    press_gain: float = 0.75

    def __post_init__(self):
        restitution_matrix(self.restitution, 4)  # each in (0, 1]
        check_tangential(self.tangential)
        check_rolling(self.law, self.tangential, self.spin, self.bed.atom_types(self.incident), f"bed {self.bed.label}")
        if self.friction_load not in FRICTION_LOADS:
            raise InputError(
                f"bed {self.bed.label}: friction_load {self.friction_load!r}: known are {', '.join(FRICTION_LOADS)}"
            )
        if self.friction_load != "net" and self.law != "gaebler":
            raise InputError(
                f"bed {self.bed.label}: friction_load {self.friction_load!r} is a setting of the thesis "
                f"law (gaebler), not of {self.law!r}"
            )
        if self.preparation not in PREPARATIONS:
            raise InputError(
                f"bed {self.bed.label}: preparation {self.preparation!r}: known are {', '.join(PREPARATIONS)}"
            )
        if self.preparation != "settled" and isinstance(self.bed, PouredBed):
            raise InputError(
                f"bed {self.bed.label}: a poured bed has no lattice to start from: its "
                f"preparation must be 'settled', not {self.preparation!r}"
            )
        if self.law not in LAWS:
            raise InputError(f"law {self.law!r}: unknown contact law (known: {', '.join(LAWS)})")
        for name in (
            "dt",
            "damping_time",
            "t_settle",
            "t_check",
            "rest_every",
            "pour_fall_times",
            "pour_damping_fall_times",
            "pour_gravity",
        ):
            if not getattr(self, name) > 0:
                raise InputError(f"bed settling: {name} = {getattr(self, name)}: must be > 0")
        if not 0 <= self.until_rest < MAX_SETTLED_KINETIC_ENERGY:
            raise InputError(
                f"bed settling: until_rest = {self.until_rest}: must be >= 0 (0: off) and below the "
                f"rest the settled bed is checked against ({MAX_SETTLED_KINETIC_ENERGY} N m g d)"
            )
        for name in ("pour_relax_fall_times", "pour_relax_gravity"):
            if not getattr(self, name) >= 0:
                raise InputError(f"bed settling: {name} = {getattr(self, name)}: must be >= 0")
        if self.pour_mu is not None:
            check_pour_mu(self.pour_mu, "bed settling: pour_mu")
        if self.pour_mu is not None and not isinstance(self.bed, PouredBed):
            raise InputError(f"bed {self.bed.label}: pour_mu is a poured bed's (a lattice is not poured)")
        _ = self.incident.radius  # the incident must have a diameter (InputError otherwise)
        self._check_press()

    def _check_press(self) -> None:
        """A press needs a poured bed periodic in x and y (the lid spans the cell) and a positive speed,
        time, relaxation and gain."""
        where = f"bed {self.bed.label}: press"
        if not (math.isfinite(self.press_stress) and self.press_stress >= 0):
            raise InputError(f"{where}: stress = {self.press_stress} Pa: a consolidation stress is >= 0 (0: no press)")
        if not self.press_stress:
            return
        if not (isinstance(self.bed, PouredBed) and self.bed.boundary() == ("p", "p")):
            raise InputError(
                f"{where}: a lid presses a poured bed periodic in x and y (its container 'periodic'); "
                f"this bed's container is {self.bed.container!r}"
            )
        for name in ("press_speed", "press_time", "press_relax", "press_gain"):
            val = getattr(self, name)
            if not (math.isfinite(val) and val > 0):
                raise InputError(f"{where}: {name.removeprefix('press_')} = {val}: must be > 0")
        if self.preparation != "settled":
            raise InputError(f"{where}: only a settled bed is pressed (preparation {self.preparation!r})")

    @property
    def press_force(self) -> float:
        """The lid's target force [N]: the consolidation stress over the periodic cell's area."""
        px, py = self.bed.period()
        return self.press_stress * px * py

    def press_include(self) -> str:
        """The press stage (``in.bed_settle``'s ``press``; LIGGGHTS's servo wall, fix
        mesh/surface/stress/servo): a flat lid over the whole periodic cell, of atom type 3 (a
        periodic bed has no side walls: its material is the lid's), starts PRESS_GAP mean diameters
        above the bed's highest point and moves down at most ``press_speed`` until the bed pushes back
        with ``press_force``, held there by the servo for ``press_time`` with the settling's drag on;
        then the lid is removed at once and the bed relaxes, damped, for ``press_relax``. The lid's
        force is logged every ``PRESS_LOG_STEPS`` steps to ``press.txt`` (time [s], force [N], the lid's
        height [m])."""
        gap = PRESS_GAP * self.bed.d
        return "\n".join(
            [
                "# the press (liggghts_inputs.runs.impact.Settling.press_include): the lid down to "
                f"{self.press_stress:g} Pa over the cell, held, removed",
                "compute        radius bed property/atom radius",
                "variable       top_atom atom z+c_radius",
                "compute        top bed reduce max v_top_atom",
                "thermo_style   custom step time v_ke c_maxov c_top",
                "run            0 post no",
                f"variable       lid_z0 equal $(c_top+{gap!r})",
                "fix            lid all mesh/surface/stress/servo file ${out}/lid.stl type 3 move 0. 0. ${lid_z0} "
                f"com 0. 0. ${{lid_z0}} ctrlPV force axis 0. 0. -1. target_val {self.press_force!r} "
                f"vel_max {self.press_speed!r} kp {self.press_gain!r}",
                "fix            lidwall all wall/gran ${contact_model} mesh n_meshes 1 meshes lid",
                f'fix            lidlog all print {PRESS_LOG_STEPS} "$(time) $(f_lid[3]) $(f_lid[9])" '
                "file ${out}/press.txt screen no title none",
                f"run            {math.ceil(self.press_time / self.dt)}",
                "unfix          lidlog",
                "unfix          lidwall",
                "unfix          lid",
                f"run            {math.ceil(self.press_relax / self.dt)}",
                "",
            ]
        )

    def lid_stl(self) -> str:
        """The lid: two triangles over the periodic cell at z = 0 (the press moves it into place)."""
        xlo, xhi, ylo, yhi = self.bed.box()
        corners = [(xlo, ylo), (xhi, ylo), (xhi, yhi), (xlo, yhi)]
        lines = ["solid lid"]
        for tri in ((0, 1, 2), (0, 2, 3)):
            lines += ["  facet normal 0 0 -1", "    outer loop"]
            lines += [f"      vertex {corners[i][0]!r} {corners[i][1]!r} 0.0" for i in tri]
            lines += ["    endloop", "  endfacet"]
        return "\n".join([*lines, "endsolid lid", ""])

    @property
    def weight_energy(self) -> float:
        """N m g d: the bed's weight lifted by one diameter [J] (mean mass; the scale of rest)."""
        b = self.bed
        return b.n_particles * b.material.mass * GRAVITY * b.d

    @property
    def gravity(self) -> float:
        """Gravity of the bed's runs [m/s^2]: none for the touching lattice."""
        return 0.0 if self.preparation == "touching" else GRAVITY

    def variables(self) -> dict:
        b = self.bed
        # a lattice written as built runs no step (LIGGGHTS's `run 0` of each stage)
        t_settle, t_check = (self.t_settle, self.t_check) if self.preparation == "settled" else (0.0, 0.0)
        return {
            "law": self.law,
            "materials": "{run}/materials.in",
            "bed": "{run}/bed.in",
            "container": "{run}/container.in",
            "wall_dump": "{run}/wall_dump.in",
            **b.domain_variables(),
            "zhi": repr(self.box_top),
            "x_park": repr(self.park[0]),
            "y_park": repr(self.park[1]),
            "d": repr(b.d),
            "d_inc": repr(self.incident.d),
            "rho_inc": repr(self.incident.rho),
            "g": repr(self.gravity),
            "dt": repr(self.dt),
            "damping": repr(b.material.mass / self.damping_time),
            "t_settle": repr(t_settle),
            "t_check": repr(t_check),
            "spin": int(self.spin),
            # the early end of the damped stage, when on (the deck's defaults: off)
            **(
                {
                    "ke_rest": repr(self.until_rest * self.weight_energy),
                    "rest_every": repr(self.rest_every),
                }
                if self.until_rest > 0 and self.preparation == "settled"
                else {}
            ),
            # compute pair/gran/local's columns: ids (3), the history, then the overlap
            "overlap_column": 4 + history_values(self.law, self.tangential, rolling_on(b.atom_types(self.incident))),
            **tangential_variables(self.law, self.tangential),
            **({"press": "{run}/press.in"} if self.press_stress else {}),
        }

    @property
    def box_top(self) -> float:
        """Top of the simulation box [m]: twice the container width (the thesis's beds), and at least
        ten diameters above the top layer (deep beds in narrow containers)."""
        b = self.bed
        return max(2.0 * b.container_width, b.top_z + 10.0 * b.d + 2.0 * self.incident.d)

    @property
    def park(self) -> tuple[float, float]:
        """(x, y) where the incident waits, at the box's top: above the middle of the container."""
        xlo, xhi, ylo, yhi = self.bed.box()
        return 0.5 * (xlo + xhi), 0.5 * (ylo + yhi)

    @property
    def fall_time(self) -> float:
        """sqrt(d/g) of the bed's (mean) diameter under the pour's gravity [s]."""
        return math.sqrt(self.bed.d / self.pour_gravity)

    def bed_include(self) -> str:
        """The lattice's atoms, the pour of a poured bed (its duration and drag from the fall time), or a
        deposited bed's grown particles."""
        b = self.bed
        if isinstance(b, PouredBed):  # (a deposited bed's include takes the pour's settings and ignores them)
            tau = self.pour_damping_fall_times * self.fall_time
            friction = None
            if self.pour_mu is not None:
                n = len(_materials(b, self.incident, _mu_min)[0])
                friction = per_pair_line("coefficientFriction", [[self.pour_mu] * n for _ in range(n)])
            return b.create_atoms_include(
                pour_steps=math.ceil(self.pour_fall_times * self.fall_time / self.dt),
                damping=b.material.mass / tau,
                gravity=self.pour_gravity,
                relax_steps=math.ceil(self.pour_relax_fall_times * self.fall_time / self.dt),
                relax_gravity=self.pour_relax_gravity or self.gravity,
                pour_friction=friction,
            )
        return b.create_atoms_include()

    def includes(self) -> dict[str, str]:
        """The files the settling deck includes, by name in the run directory."""
        press = {"press.in": self.press_include(), "lid.stl": self.lid_stl()} if self.press_stress else {}
        return {
            **press,
            "bed.in": self.bed_include(),
            "container.in": self.bed.container_include(),
            "wall_dump.in": (
                self.bed.wall_history_dump() if self.law == "gaebler" else "# a stock law: no wall histories to dump\n"
            ),
        }

    def parameters(self) -> dict:
        b = self.bed
        return {
            "law": self.law,
            "bed": b.label,
            "depth": b.depth,
            "container": b.container,
            "gap": b.gap,
            "bed_material": b.material.as_dict(),
            "wall": b.wall.as_dict(),
            "bottom": b.bottom_material.as_dict(),
            "stacking": b.stacking,
            "incident": self.incident.as_dict(),
            "spin": self.spin,
            "stock_restitution": self.restitution,
            "preparation": self.preparation,
            "tangential": self.tangential,
            "friction_load": self.friction_load,
            "pour": (
                {
                    "fall_times": self.pour_fall_times,
                    "damping_fall_times": self.pour_damping_fall_times,
                    **(
                        {
                            "gravity_mps2": self.pour_gravity,
                            "relax_fall_times": self.pour_relax_fall_times,
                            "relax_gravity_mps2": self.pour_relax_gravity,
                        }
                        if self.pour_gravity != GRAVITY or self.pour_relax_fall_times
                        else {}
                    ),
                    **({"mu": self.pour_mu} if self.pour_mu is not None else {}),
                    "diameters_m": b.diameters(),
                    "seeds": b.seeds(),
                    "insert_fraction": b.insert_fraction,
                }
                if isinstance(b, PouredBed) and b.deposition is None
                else None
            ),
            **({"deposition": b.deposition} if isinstance(b, PouredBed) and b.deposition is not None else {}),
            "hooke_characteristic_velocity_mps": self.characteristic_velocity,
            **(
                {
                    "press": {
                        "stress_Pa": self.press_stress,
                        "force_N": self.press_force,
                        "speed_mps": self.press_speed,
                        "time_s": self.press_time,
                        "relax_s": self.press_relax,
                        "gain": self.press_gain,
                        "lid": b.wall.as_dict(),
                    }
                }
                if self.press_stress
                else {}
            ),
            "deck_variables": self.variables(),
        }


def _mu_min(a: Material, b: Material) -> float:
    return min(a.mu, b.mu)


def _grid_variables(bed: Bed, ranks: int) -> dict:
    px, py, pz = bed.processor_grid(ranks)
    return {"px": px, "py": py, "pz": pz} if ranks > 1 else {}


def simulate_settling(
    s: Settling, dest: Path, mu=_mu_min, ranks: int = 1, launcher: str = "mpirun", job_log: Path | None = None
) -> Path:
    """Settle ``s.bed`` into the run directory ``dest`` (bed.restart, dumps, run.json) on ``ranks``
    MPI ranks. ``run.json["engine"]`` holds the deck's residual kinetic energy and largest overlap,
    and ``valid``: whether impacts may run on the bed (finite energy, overlap < MAX_SETTLED_OVERLAP d)."""
    types, mu_m = _materials(s.bed, s.incident, mu)
    mats = materials_include(
        types, mu_m, s.restitution, s.characteristic_velocity, repulsive_friction=s.friction_load == "repulsive"
    )
    prov = provenance("in.bed_settle", [f"laws/{s.law}.in"], materials=mats)

    def finish(work: Path) -> dict:
        ke, max_overlap, count, damped = (float(x) for x in (work / "settle.txt").read_text().split()[:4])
        max_overlap = max(max_overlap, 0.0)  # the reduction of no contact at all is -1e20
        reasons = []
        if not (math.isfinite(ke) and max_overlap < MAX_SETTLED_OVERLAP * s.bed.d):
            reasons.append(
                f"collapsed: largest overlap {max_overlap:.3g} m (>= {MAX_SETTLED_OVERLAP} d) or kinetic energy {ke}"
            )
        ke_limit = s.rest_energy or MAX_SETTLED_KINETIC_ENERGY * s.weight_energy
        limit_text = "the configured rest energy" if s.rest_energy else f"{MAX_SETTLED_KINETIC_ENERGY} N m g d"
        if math.isfinite(ke) and ke >= ke_limit:
            reasons.append(
                f"not at rest: kinetic energy {ke:.3g} J >= {limit_text} = "
                f"{ke_limit:.3g} J (a longer beds.settle.t_settle, or a weaker drag: a larger "
                "beds.settle.damping_time, lets it fall into place)"
            )
        if int(count) != s.bed.n_particles:
            reasons.append(
                f"only {int(count)} of {s.bed.n_particles} particles in the bed (the random insertion "
                "found no room for the others: a lower beds.pour.insert_fraction or a wider container)"
            )
        return {
            "kinetic_energy_J": ke,
            "max_overlap_m": max_overlap,
            "particles": int(count),
            "damped_s": damped,
            "valid": not reasons,
            "not_valid_because": reasons,
            "valid_definition": f"every particle there, at rest (kinetic energy < {limit_text}, {ke_limit:.3g} J), "
            f"largest overlap < {MAX_SETTLED_OVERLAP} d",
        }

    return run_deck(
        "in.bed_settle",
        {**s.variables(), **_grid_variables(s.bed, ranks)},
        {"materials.in": mats, **s.includes()},
        Path(dest),
        ranks=ranks,
        launcher=launcher,
        finish=finish,
        job_log=job_log,
        record={"kind": "settling", "parameters": s.parameters(), "provenance": prov},
        simulated=s.t_settle + s.t_check + s.press_time + s.press_relax if s.press_stress else None,
    )


# long: an impact's checks, start point, deck variables and record, from one set of fields
@dataclass(frozen=True)
class Impact:
    """One impact on a settled bed.

    Parameters
    ----------
    settling : Settling   the bed, law and incident material
    case : int            impact case 1, 2 or 3 (thesis Fig 4.6) on a lattice bed; on a poured bed
                          the point: 0 the middle, k >= 1 the k-th random point (PouredBed.impact_xy)
    v : float             impact speed [m/s]
    dt_fraction : float   time step / Hertz contact time of incident and bed particle at v
    t_free, t_check : float  contact-free time that ends the run, and check interval [s]
    t_end : float         > 0: run exactly this long (picture sequences) [s]
    t_max : float         longest run [s]
    frame_every, frame_until : float  full-bed frames every frame_every (0: every step) until
                          frame_until (0: no frames) [s]
    contacts : bool       with the frames, every particle-particle contact force
    incident : Material   the incident particle (default: the settling's)
    restitution : float or 4x4 matrix  for stock laws (default: the settling's)
    point : (float, float)  a poured bed's chosen point for this case, as fractions of the
                          container's width and depth (config impacts.points; default: the case's own)
    free_every : int      the incident's dump interval while it flies up free of contact [steps]
                          (every step while it touches anything or moves down; 1: every step)
    final_dump : bool     write every atom's final state (``dump.final``; the fouling study classifies
                          from it); the thesis's impacts need only the bed's kinetic energy, which
                          the deck prints
    keep_every : int      what of the incident's dump is stored (:func:`thin_incident_dump`): in
                          every stretch of frames in which it touches something, or touches
                          nothing, the first, the last and every keep_every-th (1: every frame)
    rebound : (str, str)  what the analysis calls the velocity ratio: after the 'last' or 'first'
                          separation, the 'vertical' component or the 'speed' (not a run parameter)
    """

    settling: Settling
    case: int
    v: float
    dt_fraction: float = 0.01
    t_free: float = 2.0e-3
    t_check: float = 2.5e-4
    t_end: float = 0.0
    t_max: float = 0.1
    frame_every: float = 0.0
    frame_until: float = 0.0
    contacts: bool = False
    incident: Material | None = None
    restitution: float | tuple | None = None
    point: tuple[float, float] | None = None
    free_every: int = 1
    keep_every: int = 1
    rebound: tuple[str, str] = ("last", "vertical")
    final_dump: bool = False

    def __post_init__(self):
        where = f"impact on {self.settling.bed.label}"
        if not (
            len(self.rebound) == 2 and self.rebound[0] in REBOUND_SEPARATIONS and self.rebound[1] in REBOUND_COMPONENTS
        ):
            raise InputError(
                f"{where}: rebound {self.rebound!r}: (separation, component) with separation in "
                f"{REBOUND_SEPARATIONS} and component in {REBOUND_COMPONENTS}"
            )
        if not (isinstance(self.v, (int, float)) and math.isfinite(self.v) and self.v > 0):
            raise InputError(f"{where}: impact speed v = {self.v} m/s: must be > 0")
        if not 0 < self.dt_fraction <= MAX_DT_FRACTION:
            raise InputError(f"{where}: dt_fraction = {self.dt_fraction}: must lie in (0, {MAX_DT_FRACTION}]")
        if not (isinstance(self.free_every, int) and self.free_every >= 1):
            raise InputError(f"{where}: free_every = {self.free_every!r}: an interval in steps, an integer >= 1")
        if not (isinstance(self.keep_every, int) and self.keep_every >= 1):
            raise InputError(f"{where}: keep_every = {self.keep_every!r}: an interval in frames, an integer >= 1")
        if self.point is not None and not self.poured:
            raise InputError(f"{where}: a chosen point is for poured beds; a lattice's impact cases are 1, 2 and 3")
        s = self.settling
        if self.incident is not None:
            check_rolling(s.law, s.tangential, s.spin, s.bed.atom_types(self.incident), where)
        self._point()  # checks case and width

    @property
    def projectile(self) -> Material:
        return self.incident if self.incident is not None else self.settling.incident

    @property
    def pair(self) -> Pair:
        return Pair(self.projectile, self.settling.bed.material)

    @property
    def dt(self) -> float:
        return self.dt_fraction * theory.hertz_contact_time(self.pair, self.v)

    @property
    def poured(self) -> bool:
        return isinstance(self.settling.bed, PouredBed)

    def _point(self) -> tuple[float, float, float | None]:
        bed = self.settling.bed
        if self.poured:
            return bed.impact_point(self.case, self.projectile, self.point)
        return bed.impact_point(self.case, self.projectile)

    def aim(self, ids, centres) -> tuple[float, float]:
        """(x, y) the incident comes down over, on the settled bed (atom ids, centres): a poured bed's
        point (:meth:`PouredBed.impact_point`); an imperfect lattice's case offset from its settled
        target particle (:meth:`Bed.case_offset`), so that case 1 stays centre-on."""
        bed = self.settling.bed
        if self.poured:
            return self._point()[:2]
        k = int(np.flatnonzero(ids == bed.target_id())[0])
        return float(centres[k, 0] + bed.case_offset(self.case)), float(centres[k, 1])

    def start(self, touch=None) -> tuple[float, float, float]:
        """The incident's centre at the start: START_GAP_STEPS steps of approach above its first touch
        (a poured bed's from its settled surface, ``touch``: :func:`liggghts_inputs.beds.surface.first_touch`;
        before the bed has settled its height is None)."""
        x, y, z = self._point()
        if self.settling.bed.from_surface:
            x, y, z = (touch.x, touch.y, touch.z) if touch is not None else (x, y, None)
        gap = START_GAP_STEPS * self.dt * self.v
        return x, y, (z + gap if z is not None else None)

    def variables(self, touch=None) -> dict:
        s = self.settling
        x0, y0, z0 = self.start(touch)
        return {
            "law": s.law,
            "materials": "{run}/materials.in",
            "restart": "{restart}",
            "container": "{run}/container.in",
            "x0": repr(x0),
            "y0": repr(y0),
            "z0": repr(z0) if z0 is not None else "{surface}",
            "v": repr(float(self.v)),
            "d_inc": repr(self.projectile.d),
            "rho_inc": repr(self.projectile.rho),
            "g": repr(s.gravity),
            "dt": repr(self.dt),
            "t_free": repr(self.t_free),
            "t_check": repr(self.t_check),
            "t_end": repr(self.t_end),
            "t_max": repr(self.t_max),
            "frame_every": repr(self.frame_every),
            "frame_until": repr(self.frame_until),
            "contacts": int(self.contacts),
            "spin": int(s.spin),
            "free_every": int(self.free_every),
            "final_dump": int(self.final_dump),
            **tangential_variables(s.law, s.tangential),
        }

    def parameters(self) -> dict:
        s, b = self.settling, self.settling.bed
        return {
            "law": s.law,
            "bed": b.label,
            "case": self.case,
            "v_mps": self.v,
            "chosen_point": self.point,
            "incident": self.projectile.as_dict(),
            "bed_material": b.material.as_dict(),
            "wall": b.wall.as_dict(),
            "bottom": b.bottom_material.as_dict(),
            "dt_fraction": self.dt_fraction,
            "t_free_s": self.t_free,
            "t_check_s": self.t_check,
            "t_end_s": self.t_end,
            "spin": s.spin,
            "gravity_mps2": s.gravity,
            "tangential": s.tangential,
            "friction_load": s.friction_load,
            "stock_restitution": self.restitution if self.restitution is not None else s.restitution,
            "incident_dump_keep_every": self.keep_every,
            "deck_variables": self.variables(),
        }


#: the incident touches something when its force less its weight exceeds this fraction of its
#: weight (in.bed_impact's inc_next and postprocess/impact.py count a contact the same way)
CONTACT_FORCE_FRACTION = 1.0e-9


def thin_incident_dump(path: Path, keep_every: int, gravity: float) -> dict:
    """Store of the incident's dump (one atom a frame) what the analysis can need: in every stretch of
    frames in which the incident touches something, or touches nothing, the first and the last frame
    and every ``keep_every``-th, so that every change of contact state (a first contact, a separation,
    the first free frame) and the last frame stay exact; rewritten in place. Returns the frames
    written and kept."""
    if keep_every <= 1 or not path.exists():
        return {"frames": None, "kept": None, "keep_every": keep_every}
    lines = path.read_text().splitlines(keepends=True)
    heads = [i for i, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    frames = [lines[a:b] for a, b in zip(heads, heads[1:] + [len(lines)])]
    if not frames or any(len(fr) != 10 or fr[3].strip() != "1" for fr in frames):
        return {"frames": len(frames), "kept": len(frames), "keep_every": keep_every}  # not one atom a frame
    touching = []
    for fr in frames:
        cols = fr[8].split()[2:]  # ITEM: ATOMS id type mass ...
        values = dict(zip(cols, (float(x) for x in fr[9].split())))
        m = values["mass"]
        fc = (values["fx"], values["fy"], values["fz"] + gravity * m)
        touching.append(math.sqrt(sum(f * f for f in fc)) > CONTACT_FORCE_FRACTION * m * GRAVITY)
    keep, start = [], 0
    for i, state in enumerate(touching):
        if i > 0 and state != touching[i - 1]:
            start = i
        last_of_stretch = i == len(touching) - 1 or touching[i + 1] != state
        if i == start or last_of_stretch or (i - start) % keep_every == 0:
            keep.append(i)
    path.write_text("".join(line for i in keep for line in frames[i]))
    return {"frames": len(frames), "kept": len(keep), "keep_every": keep_every}


# long: the impact's run in order: the bed's validity, the start point on its surface, the launch, the thinned
#   dump
def simulate_impact(
    imp: Impact,
    bed_run: Path,
    dest: Path,
    mu=_mu_min,
    ranks: int = 1,
    launcher: str = "mpirun",
    job_log: Path | None = None,
) -> Path:
    """Run ``imp`` on the settled bed in run directory ``bed_run`` (its bed.restart) into the run
    directory ``dest``, on ``ranks`` MPI ranks (processor grid: :meth:`Bed.processor_grid`).

    Not run on a bed its settling found collapsed (``run.json["engine"]["valid"]``): then ``dest``
    holds only ``run.json`` with ``not_run`` saying why. A stock law may crash the engine (LIGGGHTS's
    thornton_ning produces NaN on some contacts): the failed run is kept, ``run.json["engine_failure"]``
    says what happened, and the analysis reports it instead of losing the comparison."""
    s = imp.settling
    bed_record = read_record(bed_run)
    restart = staged_restart(bed_run)  # gzipped: decompressed into the run's scratch directory
    stage = {"bed.restart": restart} if restart.suffix == ".gz" else {}
    types, mu_m = _materials(s.bed, imp.projectile, mu)
    mats = materials_include(
        types,
        mu_m,
        imp.restitution if imp.restitution is not None else s.restitution,
        s.characteristic_velocity,
        repulsive_friction=s.friction_load == "repulsive",
    )
    prov = provenance("in.bed_impact", [f"laws/{s.law}.in", "sinter.in"], materials=mats, restart=restart)
    touch = None
    if s.bed.from_surface and bed_record["engine"]["valid"]:
        ids, centres, radii = settled_spheres(bed_run)
        x, y = imp.aim(ids, centres)
        touch = first_touch(ids, centres, radii, x, y, imp.projectile.radius, period=s.bed.period())
    record = {
        "kind": "impact",
        "parameters": imp.parameters(),
        "provenance": prov,
        "dt_s": imp.dt,
        "settled_bed": bed_record["engine"],
        "first_touch": dataclasses.asdict(touch) if touch is not None else None,
    }
    read_as = "{run}/bed.restart" if stage else str(restart.resolve())
    variables = {k: (read_as if v == "{restart}" else v) for k, v in imp.variables(touch).items()}
    variables.update(_grid_variables(s.bed, ranks))
    if not bed_record["engine"]["valid"]:
        because = "; ".join(bed_record["engine"]["not_valid_because"])
        return record_only(
            dest,
            {
                **record,
                "deck": "in.bed_impact",
                "variables": variables,
                "mpi_ranks": ranks,
                "not_run": f"the settled bed {restart} is not valid: {because}; not run",
                "engine_failure": None,
            },
        )
    try:

        def finish(work: Path) -> dict:
            return {"incident_dump": thin_incident_dump(work / "dump.incident", imp.keep_every, s.gravity)}

        return run_deck(
            "in.bed_impact",
            variables,
            {"materials.in": mats, "container.in": s.bed.container_include()},
            Path(dest),
            keep_failed=s.law != "gaebler",
            ranks=ranks,
            launcher=launcher,
            record=record,
            job_log=job_log,
            finish=finish,
            stage=stage,
        )
    except EngineFailure as err:
        if err.run_dir is None:
            raise
        return err.run_dir
