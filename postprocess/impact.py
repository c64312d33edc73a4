"""A particle hitting a bed: settling the bed once, then each impact on it.

Settling (``liggghts_inputs/in.bed_settle``): the bed is built on its lattice
(:mod:`postprocess.bed`), falls into its static equilibrium under gravity with
a temporary viscous drag (the thesis law has no damping of its own), the drag
is removed, an undamped stretch follows, and the bed is written as a LIGGGHTS
restart with its contact histories. Its summary records the residual kinetic
energy and the largest contact overlap against the law's elastic limit (a
settled bed must carry no plastic deformation).

Impact (``in.bed_impact``): the incident particle starts just above its target
moving straight down. The run stops by itself once the incident particle has
been free of contact for ``t_free`` after its first contact (checked every
``t_check``). The rebound velocity is its vertical velocity right after the
last separation, v_z(t_end) + g (t_end - t_sep) (free flight under gravity in
between); the velocity ratio is that over the impact speed.
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import theory
from .bed import Bed
from .collision import LAWS, MAX_DT_FRACTION, kinetic_energy
from .dump import read_dump, read_local_dump
from .engine import (HOOKE_CHARACTERISTIC_VELOCITY, EngineFailure, materials_include, restitution_matrix,
                     run_deck)
from .materials import InputError, Material, Pair
from .provenance import provenance

GRAVITY = 9.81
#: a settled bed whose largest contact overlap exceeds this fraction of d has collapsed (particles
#: interpenetrating: seen with LIGGGHTS's thornton_ning); its impacts are not run
MAX_SETTLED_OVERLAP = 0.05
#: start gap between incident and target surfaces, in steps of approach
START_GAP_STEPS = 5.5


def _materials(bed: Bed, incident: Material, mu_rule):
    """The bed decks' atom types (:meth:`Bed.atom_types`) and their friction matrix."""
    types = bed.atom_types(incident)
    return types, [[mu_rule(a, b) for b in types] for a in types]


@dataclass(frozen=True)
class Settling:
    """Settling a bed for one law.

    Parameters
    ----------
    law : str, bed : Bed, incident : Material (parked above the bed, see in.bed_settle)
    dt : float        time step [s]
    damping_time : float  relaxation time m / c of the settling drag c [s]
    t_settle, t_check : float   damped and undamped durations [s]
    spin : bool; restitution : float or 4x4 matrix of atom-type pairs (stock laws)
    characteristic_velocity : float  stock hooke's characteristicVelocity [m/s]
    """

    law: str
    bed: Bed
    incident: Material
    dt: float = 1.0e-6
    damping_time: float = 1.5e-4
    t_settle: float = 0.01
    t_check: float = 0.005
    spin: bool = False
    restitution: float | tuple = 1.0
    characteristic_velocity: float = HOOKE_CHARACTERISTIC_VELOCITY

    def __post_init__(self):
        restitution_matrix(self.restitution, 4)  # each in (0, 1]
        if self.law not in LAWS:
            raise InputError(f"law {self.law!r}: unknown contact law (known: {', '.join(LAWS)})")
        for name in ("dt", "damping_time", "t_settle", "t_check"):
            if not getattr(self, name) > 0:
                raise InputError(f"bed settling: {name} = {getattr(self, name)}: must be > 0")
        self.incident.radius

    def variables(self) -> dict:
        b = self.bed
        return {"law": self.law, "materials": "{run}/materials.in", "bed": "{run}/bed.in",
                "width": repr(b.container_width), "d": repr(b.d), "rho": repr(b.material.rho),
                "d_inc": repr(self.incident.d), "rho_inc": repr(self.incident.rho), "g": repr(GRAVITY),
                "dt": repr(self.dt), "damping": repr(b.material.mass / self.damping_time),
                "t_settle": repr(self.t_settle),
                "t_check": repr(self.t_check), "spin": int(self.spin),
                "wall_history": int(self.law == "gaebler")}


def _mu_min(a: Material, b: Material) -> float:
    return min(a.mu, b.mu)


def _grid_variables(bed: Bed, ranks: int) -> dict:
    px, py, pz = bed.processor_grid(ranks)
    return {"px": px, "py": py, "pz": pz} if ranks > 1 else {}


def settle(s: Settling, dest: Path, mu=_mu_min, ranks: int = 1, launcher: str = "mpirun") -> dict:
    """Settle ``s.bed`` into ``dest`` (bed.restart, dumps, summary.json) on ``ranks`` MPI ranks."""
    types, mu_m = _materials(s.bed, s.incident, mu)
    mats = materials_include(types, mu_m, s.restitution, s.characteristic_velocity)
    out = run_deck("in.bed_settle", {**s.variables(), **_grid_variables(s.bed, ranks)},
                   {"materials.in": mats, "bed.in": s.bed.create_atoms_include()}, Path(dest),
                   ranks=ranks, launcher=launcher)
    ke = float((out / "settle.txt").read_text().split()[0])
    # in.bed_settle dumps: ids [1-3], the law's history [4-6] (gaebler: delta_max, delta_p, R_c), overlap [7]
    contacts = read_local_dump(out / "dump.contacts")
    pair = Pair(s.bed.material, s.bed.material)
    d_el = theory.elastic_limit_overlap(pair)
    overlaps = contacts["c_contacts[7]"].to_numpy()
    hist_max = contacts["c_contacts[4]"].to_numpy()
    yielded = int(np.sum(contacts["c_contacts[6]"].to_numpy() > 0)) if s.law == "gaebler" else 0
    traj = read_dump(out / "dump.settled")
    y_max = float(np.max(np.abs(traj["y"][0])))
    walls = wall_contacts(s, out, traj)
    summary = {
        "bed": s.bed.label, "law": s.law, "particles": s.bed.n_particles, "layers": s.bed.layers,
        "width_particles": s.bed.width, "container_width_m": s.bed.container_width,
        "kinetic_energy_J": ke, "contacts": int(len(contacts)),
        "max_overlap_m": float(overlaps.max()) if len(overlaps) else 0.0,
        "max_history_overlap_m": float(hist_max.max()) if (len(hist_max) and s.law == "gaebler") else None,
        "elastic_limit_overlap_m": d_el,
        "yielded_contacts": yielded,
        **walls,
        "max_abs_y_m": y_max,
        "valid": bool(np.isfinite(ke) and (not len(overlaps) or overlaps.max() < MAX_SETTLED_OVERLAP * s.bed.d)),
        "parameters": {"law": s.law, "bed_material": s.bed.material.as_dict(), "wall": s.bed.wall.as_dict(),
                       "bottom": s.bed.bottom_material.as_dict(), "stacking": s.bed.stacking,
                       "incident": s.incident.as_dict(), "deck_variables": s.variables()},
        "provenance": provenance("in.bed_settle", [f"laws/{s.law}.in"]),
        "mpi_ranks": ranks,
    }
    summary["provenance"]["materials_include_sha256"] = hashlib.sha256(mats.encode()).hexdigest()
    (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    return summary


def wall_contacts(s: Settling, out: Path, traj) -> dict:
    """The settled bed's particle-wall contacts: overlaps from the geometry (bottom z = 0, side
    walls x = 0 and x = W), each against its own pair's elastic limit (the perspex bottom and walls
    yield before nylon: sigma_y 76 against 86 MPa), and, for the thesis law, the largest delta_max
    and the number of yielded contacts (R_c > 0) in the walls' own histories (dump.walls).
    ``traj``: the settled bed (dump.settled)."""
    bed_atoms = traj["type"][0] == 1
    x, z, r = (traj[c][0][bed_atoms] for c in ("x", "z", "radius"))
    W = s.bed.container_width
    walls = {"bottom": (r - z, s.bed.bottom_material), "left": (r - x, s.bed.wall),
             "right": (r - (W - x), s.bed.wall)}
    result = {"wall_contacts": 0, "max_wall_overlap_fraction": 0.0, "yielded_wall_contacts": 0,
              "max_wall_history_overlap_fraction": None}
    hist = read_dump(out / "dump.walls") if s.law == "gaebler" else None
    for name, (overlap, material) in walls.items():
        d_el = theory.elastic_limit_overlap(Pair(s.bed.material, material, wall=True))
        touching = overlap > 0
        result["wall_contacts"] += int(touching.sum())
        if touching.any():
            result["max_wall_overlap_fraction"] = max(result["max_wall_overlap_fraction"],
                                                      float(overlap[touching].max() / d_el))
        if hist is not None:
            dmax = hist[f"f_history_{name}[1]"][0]
            result["yielded_wall_contacts"] += int(np.sum(hist[f"f_history_{name}[3]"][0] > 0))
            frac = float(dmax.max() / d_el) if len(dmax) else 0.0
            prev = result["max_wall_history_overlap_fraction"] or 0.0
            result["max_wall_history_overlap_fraction"] = max(prev, frac)
    return result


@dataclass(frozen=True)
class Impact:
    """One impact on a settled bed.

    Parameters
    ----------
    settling : Settling   the bed, law and incident material
    case : int            impact case 1, 2 or 3 (thesis Fig 4.6)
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

    def __post_init__(self):
        where = f"impact on {self.settling.bed.label}"
        if not (isinstance(self.v, (int, float)) and math.isfinite(self.v) and self.v > 0):
            raise InputError(f"{where}: impact speed v = {self.v} m/s: must be > 0")
        if not 0 < self.dt_fraction <= MAX_DT_FRACTION:
            raise InputError(f"{where}: dt_fraction = {self.dt_fraction}: must lie in (0, {MAX_DT_FRACTION}]")
        self.settling.bed.impact_point(self.case, self.projectile)  # checks case and width

    @property
    def projectile(self) -> Material:
        return self.incident if self.incident is not None else self.settling.incident

    @property
    def pair(self) -> Pair:
        return Pair(self.projectile, self.settling.bed.material)

    @property
    def dt(self) -> float:
        return self.dt_fraction * theory.hertz_contact_time(self.pair, self.v)

    def start(self) -> tuple[float, float]:
        x, z = self.settling.bed.impact_point(self.case, self.projectile)
        gap = START_GAP_STEPS * self.dt * self.v
        return x, z + gap

    def variables(self) -> dict:
        s, b = self.settling, self.settling.bed
        x0, z0 = self.start()
        return {"law": s.law, "materials": "{run}/materials.in", "restart": "{restart}",
                "width": repr(b.container_width), "x0": repr(x0), "z0": repr(z0), "v": repr(float(self.v)),
                "d_inc": repr(self.projectile.d), "rho_inc": repr(self.projectile.rho), "g": repr(GRAVITY),
                "dt": repr(self.dt), "t_free": repr(self.t_free), "t_check": repr(self.t_check),
                "t_end": repr(self.t_end), "t_max": repr(self.t_max), "frame_every": repr(self.frame_every),
                "frame_until": repr(self.frame_until), "contacts": int(self.contacts), "spin": int(s.spin)}


def impact(imp: Impact, restart: Path, dest: Path, mu=_mu_min, ranks: int = 1, launcher: str = "mpirun") -> dict:
    """Run ``imp`` on the settled bed ``restart`` into ``dest`` (dumps and summary.json), on
    ``ranks`` MPI ranks (processor grid: :meth:`Bed.processor_grid`)."""
    s = imp.settling
    types, mu_m = _materials(s.bed, imp.projectile, mu)
    mats = materials_include(types, mu_m, imp.restitution if imp.restitution is not None else s.restitution,
                             s.characteristic_velocity)
    variables = {k: (str(Path(restart).resolve()) if v == "{restart}" else v) for k, v in imp.variables().items()}
    variables.update(_grid_variables(s.bed, ranks))
    bed_summary = json.loads((Path(restart).parent / "summary.json").read_text())
    if not bed_summary.get("valid", True):
        Path(dest).mkdir(parents=True, exist_ok=True)
        summary = failure_summary(imp, [f"the settled bed {restart} is not valid: largest overlap "
                                        f"{bed_summary['max_overlap_m']:.3g} m (> {MAX_SETTLED_OVERLAP} d) or "
                                        f"kinetic energy {bed_summary['kinetic_energy_J']}; not run"])
        summary["provenance"] = provenance("in.bed_impact", [f"laws/{s.law}.in"])
        (Path(dest) / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
        return summary
    try:
        # a stock law may crash the engine (LIGGGHTS's thornton_ning produces NaN on some contacts):
        # keep the failed run and say so in its summary instead of losing the comparison
        out = run_deck("in.bed_impact", variables, {"materials.in": mats}, Path(dest),
                       keep_failed=s.law != "gaebler", ranks=ranks, launcher=launcher)
        summary = analyse(imp, out)
    except EngineFailure as err:
        if err.run_dir is None:
            raise
        out = err.run_dir
        summary = failure_summary(imp, str(err).splitlines()[-20:])
    summary["settled_bed"] = bed_summary["kinetic_energy_J"]
    summary["settled_bed_ratio_to_incident"] = summary["settled_bed"] / summary["incident_kinetic_energy_J"]
    summary["provenance"] = provenance("in.bed_impact", [f"laws/{s.law}.in"])
    summary["provenance"]["materials_include_sha256"] = hashlib.sha256(mats.encode()).hexdigest()
    summary["provenance"]["bed_restart_sha256"] = hashlib.sha256(Path(restart).read_bytes()).hexdigest()
    summary["mpi_ranks"] = ranks
    (out / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True) + "\n")
    return summary


def contact_intervals(t: np.ndarray, touching: np.ndarray) -> list[tuple[float, float]]:
    """(start, end) times of the runs of True in ``touching``; end is the first free frame."""
    out = []
    edges = np.diff(touching.astype(int))
    starts = list(np.nonzero(edges == 1)[0] + 1)
    ends = list(np.nonzero(edges == -1)[0] + 1)
    if touching[0]:
        starts.insert(0, 0)
    for i, a in enumerate(starts):
        b = ends[i] if i < len(ends) else None
        out.append((float(t[a]), float(t[b]) if b is not None else None))
    return out


def failure_summary(imp: Impact, log_tail: list[str]) -> dict:
    """The summary of an impact the engine did not finish: every result None, the reason kept."""
    s = imp.settling
    return {"law": s.law, "bed": s.bed.label, "layers": s.bed.layers, "case": imp.case, "v_mps": imp.v,
            "incident": imp.projectile.name, "velocity_ratio": None, "rebound_velocity_mps": None,
            "speed_ratio": None, "rebound_speed_mps": None,
            "rebound_resolved": False, "first_contact_s": None, "last_separation_s": None, "contacts": [],
            "n_contacts": 0, "incident_kinetic_energy_J": 0.5 * imp.projectile.mass * imp.v ** 2,
            "bed_kinetic_energy_end_J": None, "bed_kinetic_energy_ratio": None,
            "energy": {"incident_in_J": 0.5 * imp.projectile.mass * imp.v ** 2, "incident_out_J": None,
                       "bed_kinetic_end_J": None, "remainder_J": None},
            "incident_lateral_velocity_mps": None, "t_end_s": None, "dt_s": imp.dt,
            "engine_failure": "\n".join(log_tail),
            "parameters": {"law": s.law, "bed": s.bed.label, "case": imp.case, "v_mps": imp.v,
                           "incident": imp.projectile.as_dict(), "deck_variables": imp.variables()}}


def analyse(imp: Impact, out: Path) -> dict:
    s = imp.settling
    inc = read_dump(out / "dump.incident")
    if not all(np.all(np.isfinite(inc[c])) for c in ("x", "z", "vx", "vz", "fx", "fz")):
        raise EngineFailure("non-finite values (NaN) in the incident particle's dump", out)
    t = (inc.steps - inc.steps[0]) * imp.dt
    m = inc["mass"][0, 0]
    fc = inc.vector("f")[:, 0] - np.array([0.0, 0.0, -GRAVITY * m])
    touching = np.linalg.norm(fc, axis=1) > 1e-9 * m * GRAVITY
    intervals = contact_intervals(t, touching)
    vz = inc["vz"][:, 0]
    if not intervals:
        raise RuntimeError(f"{out}: the incident particle never touched the bed")
    t_sep = intervals[-1][1]
    free = t_sep is not None and (t[-1] - t_sep) >= imp.t_free - 1e-12
    v_rebound = float(vz[-1] + GRAVITY * (t[-1] - t_sep)) if t_sep is not None else None
    final = read_dump(out / "dump.final")
    ke_bed = kinetic_energy(final, 0, mask=final["type"][0] == 1)
    ke_inc = 0.5 * m * imp.v ** 2
    # free flight: the horizontal components stay as they left the bed, v_z gains g (t - t_sep)
    v_lateral = float(np.hypot(inc["vx"][-1, 0], inc["vy"][-1, 0]))
    rebound_speed = float(np.hypot(v_rebound, v_lateral)) if t_sep is not None else None
    ke_out = 0.5 * m * rebound_speed ** 2 if free else None
    x0, z0 = imp.start()
    return {
        "law": s.law, "bed": s.bed.label, "layers": s.bed.layers, "case": imp.case, "v_mps": imp.v,
        "incident": imp.projectile.name,
        # the ratio the figures draw: the vertical rebound velocity over the (vertical) impact
        # speed; the thesis says "rebound velocity divided by the incident velocity" (§4.2.2)
        "velocity_ratio": (v_rebound / imp.v) if free else None,
        "velocity_ratio_definition": "vertical: v_z right after the last separation / impact speed",
        "rebound_velocity_mps": v_rebound if free else None,
        # the same with the full rebound speed |v| (vertical and sideways motion)
        "speed_ratio": (rebound_speed / imp.v) if free else None,
        "rebound_speed_mps": rebound_speed if free else None,
        "rebound_resolved": bool(free),
        "first_contact_s": intervals[0][0],
        "last_separation_s": t_sep,
        "contacts": [{"start_s": a, "end_s": b} for a, b in intervals],
        "n_contacts": len(intervals),
        "incident_kinetic_energy_J": ke_inc,
        "bed_kinetic_energy_end_J": ke_bed,
        "bed_kinetic_energy_ratio": ke_bed / ke_inc,
        "energy": {  # the incident's balance against the bed [J]; the remainder is stored
            "incident_in_J": ke_inc,  # (elastic, gravitational) or dissipated (plastic, friction, adhesion)
            "incident_out_J": ke_out,
            "bed_kinetic_end_J": ke_bed,
            "remainder_J": (ke_inc - ke_out - ke_bed) if free else None,
        },
        "incident_lateral_velocity_mps": float(inc["vx"][-1, 0]),
        "t_end_s": float(t[-1]),
        "dt_s": imp.dt,
        "start": {"x_m": x0, "z_m": z0},
        "parameters": {"law": s.law, "bed": s.bed.label, "case": imp.case, "v_mps": imp.v,
                       "incident": imp.projectile.as_dict(), "bed_material": s.bed.material.as_dict(),
                       "wall": s.bed.wall.as_dict(), "dt_fraction": imp.dt_fraction, "t_free_s": imp.t_free,
                       "t_check_s": imp.t_check, "t_end_s": imp.t_end, "spin": s.spin,
                       "deck_variables": imp.variables()},
    }
