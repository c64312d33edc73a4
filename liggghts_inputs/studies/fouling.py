"""The fouling layer (thesis 3.1): micron bronze particles hitting a powdery bronze bed, as regime maps.

The thesis's experiments (3.1.3, Figs 3.7, 3.8, Table 3.1) shot bronze particles of three sieved
batches (29, 52 and 75 um mean diameter, 3.1.2) straight down onto a powdery bed of batch-1
particles and saw them stick, bounce, or knock bed particles out, with overlapping speed ranges.
Its DEM never reached that scale. This module plans the counterpart runs; what each outcome is,
is the analysis's (:mod:`postprocess.fouling`).

- The bed (:meth:`Study.bed`): a :class:`~liggghts_inputs.beds.PouredBed` of the bed material,
  poured from batch ``fouling.bed_batch`` (its mean diameter and relative spread; config
  ``fouling.beds``: particles, container width and depth in mean diameters, seed), periodic in x
  and y (an unbounded layer) on a plate (``fouling.bottom``).
  It is poured with LIGGGHTS's elastic hertz law under a gravity ``fouling.pour.gravity`` many
  times the earth's (a micron bed under 9.81 m/s^2 would need 10^6 steps to fall into place),
  relaxed under 9.81 m/s^2 until its contacts unload, and then settled with the thesis law, its
  adhesion included, under 9.81 m/s^2 (``in.bed_settle``).
- An impact (:meth:`Study.impact`): ensemble member k >= 1 of a batch at speed v comes straight
  down over the bed's k-th random point (:meth:`PouredBed.impact_xy`), with a diameter drawn from
  the batch's normal distribution truncated at +-2.5 sd (:meth:`Batch.diameter`, seeded by the
  bed's seed, the batch and k). Points and diameters do not depend on the speed: every speed of a
  batch sees the same ensemble (common random numbers, so that the map's speed dependence is not
  sampling noise).
- One time step for the whole study: ``fouling.dt_fraction`` of the Hertz contact time (eq 4.4)
  of two of the bed's smallest particles at ``fouling.dt_speed``, at least the highest speed (the
  stiffest contact it meets).
- A sintered bed (``fouling.sinter``, thesis 3.1.4): the settled bed's contacts become sintered
  necks of X/D = ``neck_ratio`` at the impact's start (model gaebler's neckRatio; ``in.bed_impact``,
  ``sinter.in``), in the whole bed or in its top ``layer`` mean diameters only. The neck is a contact
  that starts yielded with the neck's contact radius (:func:`liggghts_inputs.physics.theory.neck_state`).
- Variants (``fouling.variants``): config changes (``materials`` and ``fouling`` keys, merged as
  the gap ledger merges them) under a name; the calibration of the surface energy and the
  parameter study are variants. ``main`` is the study as configured.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
from dataclasses import dataclass

import numpy as np

from liggghts_inputs.beds import DepositedBed, PouredBed
from liggghts_inputs.config import check_speed, merged
from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Material, Pair
from liggghts_inputs.runs.collision import LAWS, MAX_DT_FRACTION, check_neck_ratio, check_tangential
from liggghts_inputs.runs.impact import FRICTION_LOADS, GRAVITY, Impact, Settling, check_pour_mu, settling_from

#: the study as configured (results/fouling/main/...)
MAIN = "main"
#: the config sections of the studies built on this one, whose entries are variants of it
#: (liggghts_inputs.studies.mechanisms, liggghts_inputs.studies.history)
SUBSTUDIES = ("mechanisms", "history")
#: a drawn diameter stays within this many standard deviations of the batch's mean
TRUNCATION_SD = 2.5


@dataclass(frozen=True)
class Batch:
    """A sieved powder (thesis 3.1.2): its name, mean diameter and standard deviation [m]."""

    name: str
    mean: float
    sd: float

    def __post_init__(self):
        where = f"fouling.batches.{self.name}"
        if not (math.isfinite(self.mean) and self.mean > 0):
            raise InputError(f"{where}: mean = {self.mean} m: a mean diameter must be > 0")
        if not (math.isfinite(self.sd) and 0 <= self.sd < self.mean / TRUNCATION_SD):
            raise InputError(
                f"{where}: sd = {self.sd} m: the standard deviation must lie in [0, mean / "
                f"{TRUNCATION_SD:g}) (a truncated draw must stay positive)"
            )

    @property
    def largest(self) -> float:
        return self.mean + TRUNCATION_SD * self.sd

    def diameter(self, seed: int, index: int, k: int) -> float:
        """Ensemble member k's diameter [m]: N(mean, sd) truncated at +-2.5 sd, drawn from a
        generator seeded by (bed seed, batch index, k) (redrawn while outside)."""
        if self.sd == 0.0:
            return self.mean
        rng = np.random.default_rng([seed, index, k])
        while True:
            z = rng.standard_normal()
            if abs(z) <= TRUNCATION_SD:
                return float(self.mean + self.sd * z)


@dataclass(frozen=True)
class FoulingImpact(Impact):
    """An impact of the fouling study: :class:`Impact` with the study's one time step ``time_step``
    [s], the incident's dump every ``incident_every`` steps (0: none; the analysis reads the final state), and
    the sintered necks the bed's contacts become at the start: X/D ``neck_ratio`` (0: none) in the
    particles whose centres lie within ``neck_layer`` [m] of the bed's highest (inf: all)."""

    time_step: float = 0.0
    incident_every: int = 0
    final_dump: bool = True
    quiet_speed: float = 0.0
    quiet_time: float = 0.0
    batch: str = ""
    member: int = 0
    neck_ratio: float = 0.0
    neck_layer: float = math.inf
    lateral: tuple[float, float] = (0.0, 0.0)

    @property
    def dt(self) -> float:
        return self.time_step

    @property
    def incidence_deg(self) -> float:
        """The incident's angle from the vertical [deg] (its horizontal velocity ``lateral`` over the
        vertical speed ``v``)."""
        return math.degrees(math.atan2(math.hypot(*self.lateral), self.v))

    def variables(self, touch=None) -> dict:
        # LIGGGHTS's time-step check in every fouling impact (its fractions: the run record's timestep.txt)
        var = {**super().variables(touch), "incident_every": int(self.incident_every), "ts_check": 1}
        if self.quiet_time > 0:
            var.update(
                {
                    "t_quiet": repr(float(self.quiet_time)),
                    "v_quiet": repr(float(self.quiet_speed)),
                    "z_escape": repr(float(self.settling.bed.d)),
                }
            )
        if any(self.lateral):
            var.update({"vx": repr(float(self.lateral[0])), "vy": repr(float(self.lateral[1]))})
        if self.neck_ratio:
            # the deck's layer is a length; a whole bed's is one no bed reaches (1 m)
            var.update(
                {
                    "neck": repr(float(self.neck_ratio)),
                    "neck_layer": repr(float(self.neck_layer if math.isfinite(self.neck_layer) else 1.0)),
                }
            )
        return var

    def parameters(self) -> dict:
        return {
            **super().parameters(),
            "batch": self.batch,
            "member": self.member,
            "incident_diameter_m": self.projectile.d,
            "time_step_s": self.time_step,
            **({"quiet_speed_mps": self.quiet_speed, "quiet_time_s": self.quiet_time} if self.quiet_time > 0 else {}),
            **(
                {"lateral_velocity_mps": list(self.lateral), "incidence_deg": self.incidence_deg}
                if any(self.lateral)
                else {}
            ),
            **(
                {
                    "neck_ratio": self.neck_ratio,
                    "neck_layer_m": self.neck_layer if math.isfinite(self.neck_layer) else None,
                }
                if self.neck_ratio
                else {}
            ),
        }


def log_speeds(lo: float, hi: float, n: int) -> list[float]:
    """n speeds from lo to hi [m/s], evenly spaced in log v, each to 3 significant figures."""
    if n == 1:
        return [float(f"{lo:.3g}")]
    return [float(f"{v:.3g}") for v in np.geomspace(lo, hi, n)]


#: a bed that cannot yield (fouling.bed_yields false): its yield stress this many times the material's
#: (bronze's 300 MPa -> 300 GPa: the elastic limit overlap, (pi y / 2 E*)^2 R*, is then about 100 R*)
NO_YIELD_FACTOR = 1000.0


def _check_physics(study: Study) -> None:
    """The law and its switches."""
    f, w = study.f, study.where
    if f["law"] not in LAWS:
        raise InputError(f"{w}: law {f['law']!r}: unknown contact law (known: {', '.join(LAWS)})")
    check_tangential(f["tangential"])
    if f["friction_load"] not in FRICTION_LOADS:
        raise InputError(f"{w}: friction_load {f['friction_load']!r}: known are {', '.join(FRICTION_LOADS)}")


def _check_materials(study: Study) -> None:
    """The bed's material and the plate's (bed_yields: a bed that cannot yield)."""
    f, w = study.f, study.where
    study.material = _material(study, f["material"], "material")
    if study.material.d is None:
        raise InputError(f"{w}: material {study.material.name!r} has no diameter d: the bed's particles need one")
    # the incidents keep the material's yield stress when bed_yields is false: a diagnostic bed whose
    # particle-particle and particle-plate contacts cannot yield (their yield stress NO_YIELD_FACTOR
    # times higher), hit by incidents that yield as before (a contact yields at the softer
    # body's 1.59 sigma_y: docs/decisions.md)
    study.incident_material = study.material
    study.bed_yields = f.get("bed_yields", True)
    if not isinstance(study.bed_yields, bool):
        raise InputError(f"{w}: bed_yields = {study.bed_yields!r}: true or false")
    if not study.bed_yields:
        study.material = dataclasses.replace(study.material, sigma_y=study.material.sigma_y * NO_YIELD_FACTOR)
    study.bottom = _material(study, f["bottom"], "bottom")
    if study.bottom.d is not None:
        raise InputError(
            f"{w}: bottom {study.bottom.name!r} is a particle material (it has a diameter d); "
            "the plate under the bed needs d: null"
        )
    if not study.bed_yields:
        study.bottom = dataclasses.replace(study.bottom, sigma_y=study.bottom.sigma_y * NO_YIELD_FACTOR)


def _check_batches(study: Study, where: str) -> None:
    """The incidents' sieved batches."""
    f, w = study.f, study.where
    if not f["batches"]:
        raise InputError(f"{w}: batches: no incident batch (at least one is needed)")
    study.batches = {}
    for name, b in f["batches"].items():
        try:
            study.batches[name] = Batch(name, float(b["mean"]), float(b["sd"]))
        except InputError as err:
            raise InputError(f"{where}: {err}") from None


def _check_runs(study: Study) -> None:
    """Speeds, ensemble, time step, how an impact ends, the settling, the pour and the classification."""
    f, w = study.f, study.where
    study.speeds = _speeds(study, f["speeds"])
    n = f["ensemble"]
    if not (isinstance(n, int) and n >= 1):
        raise InputError(f"{w}: ensemble = {n!r}: an ensemble needs at least one impact per speed")
    study.ensemble = n
    if not (math.isfinite(f["dt_speed"]) and f["dt_speed"] >= max(study.speeds)):
        raise InputError(
            f"{w}: dt_speed = {f['dt_speed']} m/s: the time step must resolve the fastest impact, "
            f"{max(study.speeds):g} m/s (dt_speed >= it)"
        )
    if not 0 < f["dt_fraction"] <= MAX_DT_FRACTION:
        raise InputError(f"{w}: dt_fraction = {f['dt_fraction']}: must lie in (0, {MAX_DT_FRACTION}]")
    for key in ("t_free", "t_check", "t_max"):
        if not f["impact"][key] > 0:
            raise InputError(f"{w}: impact.{key} = {f['impact'][key]} s: must be > 0")
    if not f["impact"]["t_max"] > f["impact"]["t_free"]:
        raise InputError(f"{w}: impact.t_max = {f['impact']['t_max']} s must exceed t_free = {f['impact']['t_free']} s")
    for key in ("quiet_fraction", "quiet_time"):
        val = f["impact"].get(key, 0.0)
        if not (math.isfinite(val) and val >= 0):
            raise InputError(
                f"{w}: impact.{key} = {val}: must be >= 0 (0: every run goes to t_free after the "
                "incident's last contact, or t_max)"
            )
    if (f["impact"].get("quiet_time", 0.0) > 0) != (f["impact"].get("quiet_fraction", 0.0) > 0):
        raise InputError(
            f"{w}: impact.quiet_time and impact.quiet_fraction end a quiet run together: set both > 0, or both 0"
        )
    for key, val in f["settle"].items():
        if not val > 0:
            raise InputError(f"{w}: settle.{key} = {val}: must be > 0")
    if f["pour"].get("mu") is not None:
        check_pour_mu(f["pour"]["mu"], f"{w}: pour.mu")
    if not f["pour"]["gravity"] >= GRAVITY:
        raise InputError(
            f"{w}: pour.gravity = {f['pour']['gravity']} m/s^2: the pour's gravity must be at "
            f"least the settling's, {GRAVITY}"
        )
    spread = f["incidence"]["spread_deg"]
    if not (math.isfinite(spread) and 0 <= spread < 30):
        raise InputError(
            f"{w}: incidence.spread_deg = {spread}: the spread of a nominally normal incidence, in [0, 30) degrees"
        )
    c = f["classify"]
    if not c["rise"] >= 0:
        raise InputError(f"{w}: classify.rise = {c['rise']}: a height in bed diameters, >= 0")


def _check_names(study: Study) -> None:
    """The batches and variants the calibration, the pictures and the studies name."""
    f, w = study.f, study.where
    cal = f["calibration"]
    study.batch(cal["batch"])
    if not (math.isfinite(cal["speed"]) and cal["speed"] > 0):
        raise InputError(f"{w}: calibration.speed = {cal['speed']} m/s: an impact speed must be > 0")
    study.batch(f["picture"]["batch"])
    if f.get("bounce_picture"):
        study.batch(f["bounce_picture"]["batch"])
    if study.variant == MAIN:
        for key, names in (
            ("calibration.variants", cal["variants"]),
            ("sintered_figure.variants", (f.get("sintered_figure") or {}).get("variants", [])),
            ("mechanisms.entries", [e for e in (f.get("mechanisms") or {}).get("entries", []) if e != MAIN]),
            ("mechanisms.sintered", (f.get("mechanisms") or {}).get("sintered", [])),
            ("mechanisms.maps", (f.get("mechanisms") or {}).get("maps", [])),
            ("history.entries", [e for e in (f.get("history") or {}).get("entries", []) if e != MAIN]),
            ("history.best", [e for e in [(f.get("history") or {}).get("best")] if e and e != MAIN]),
            ("edges.variants", [e for e in (f.get("edges") or {}).get("variants", []) if e != MAIN]),
            (
                "bounce_picture.variant",
                [e for e in [(f.get("bounce_picture") or {}).get("variant")] if e and e != MAIN],
            ),
        ):
            for name in names:
                if name not in f.get("variants", {}):
                    raise InputError(f"{w}: {key}: {name!r} is not in fouling.variants")
    study.map_batches = list(f.get("map_batches") or study.batches)
    for name in study.map_batches:
        study.batch(name)


def _check_sinter(study: Study) -> None:
    """The sintered necks and layer."""
    f, w = study.f, study.where
    sinter = f.get("sinter") or {}
    study.neck_ratio = 0.0
    if sinter.get("neck_ratio") is not None:
        study.neck_ratio = check_neck_ratio(sinter["neck_ratio"], f"{w}: sinter.neck_ratio")
        if f["law"] != "gaebler":
            raise InputError(f"{w}: sinter.neck_ratio: sintered necks are model gaebler's; law is {f['law']!r}")
    layer = sinter.get("layer")
    if layer is not None and not (isinstance(layer, (int, float)) and math.isfinite(layer) and layer > 0):
        raise InputError(
            f"{w}: sinter.layer = {layer!r}: the sintered top layer's thickness in bed "
            "diameters must be > 0 (null: the whole bed)"
        )
    if layer is not None and not study.neck_ratio:
        raise InputError(f"{w}: sinter.layer = {layer}: a sintered layer needs sinter.neck_ratio")
    study.sinter_layer = float(layer) if layer is not None else None


def _check_beds(study: Study) -> None:
    """The ranks and the beds, each fitting its incidents (and its necks)."""
    f, w = study.f, study.where
    r = f.get("ranks", 1)
    if not (isinstance(r, int) and r >= 1):
        raise InputError(f"{w}: ranks = {r!r}: the number of MPI ranks must be an integer >= 1")
    study.beds = {name: study._bed(name, spec) for name, spec in f["beds"].items()}
    if f["bed"] not in study.beds:
        raise InputError(f"{w}: bed {f['bed']!r}: not in fouling.beds (defined: {', '.join(study.beds)})")
    for name, bed in study.beds.items():
        _check_fits(study, name, bed)
        if study.neck_ratio:
            _check_necks(study, name, bed)


def _check_fits(study: Study, name: str, bed: PouredBed) -> None:
    """An incident must be smaller than half the periodic cell (it would meet its own image)."""
    narrow = min(bed.container_width, bed.container_depth)
    for b in study.batches.values():
        if b.largest >= 0.5 * narrow:
            raise InputError(
                f"{study.where}: beds.{name}: batch {b.name}'s largest incident "
                f"({b.largest * 1e6:.4g} um, mean + {TRUNCATION_SD:g} sd) is larger than half "
                "the bed's "
                f"width ({narrow * 1e6:.4g} um): the periodic bed must be more than twice as wide "
                "as the incident"
            )


def _check_necks(study: Study, name: str, bed: PouredBed) -> None:
    """The engine computes a stretched neck out to NECK_REACH (R_i + R_j) past touching: a neck of
    the bed's smallest particles must break before that (it refuses the run otherwise)."""
    small = dataclasses.replace(study.material, d=min(bed.diameters()))
    stretch = theory.neck_state(Pair(small, small), study.neck_ratio)["delta_r"]
    if stretch >= theory.NECK_REACH * small.d:
        raise InputError(
            f"{study.where}: beds.{name}: a neck of X/D {study.neck_ratio} between its smallest "
            f"particles ({small.d * 1e6:.3g} um) stretches {stretch:.3g} m before it breaks, more "
            f"than the {theory.NECK_REACH:g} (R_i + R_j) the engine computes necks to: "
            "particles this small cannot be sintered"
        )


def _material(study: Study, name: str, key: str) -> Material:
    props = study.cfg["materials"].get(name)
    if props is None:
        raise InputError(
            f"{study.where}: {key}: unknown material {name!r} (defined: {', '.join(sorted(study.cfg['materials']))})"
        )
    try:
        return Material(name=name, **props)
    except InputError as err:
        raise InputError(f"{study.where}: {key}: {err}") from None


def _speeds(study: Study, spec) -> list[float]:
    if isinstance(spec, dict):
        lo, hi, n = spec["min"], spec["max"], spec["n"]
        if not (isinstance(n, int) and n >= 1):
            raise InputError(f"{study.where}: speeds.n = {n!r}: at least one speed")
        if not (math.isfinite(lo) and lo > 0):
            raise InputError(f"{study.where}: speeds.min = {lo} m/s: an impact speed must be > 0")
        if not (math.isfinite(hi) and hi >= lo):
            raise InputError(f"{study.where}: speeds.max = {hi} m/s: must be >= speeds.min = {lo} m/s")
        return log_speeds(lo, hi, n)
    if not spec:
        raise InputError(f"{study.where}: speeds: no impact speed")
    for i, v in enumerate(spec):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise InputError(f"{study.where}: speeds[{i}] = {v} m/s: an impact speed must be > 0")
    return [float(v) for v in spec]


class _Beds:
    """The study's beds and their settlings (a part of :class:`Study`)."""

    def bed(self, name: str | None = None) -> PouredBed:
        name = name or self.f["bed"]
        if name not in self.beds:
            raise InputError(f"{self.where}: bed {name!r}: not in fouling.beds (defined: {', '.join(self.beds)})")
        return self.beds[name]

    def _bed(self, name: str, spec: dict) -> PouredBed:
        pb = self.batch(self.f["bed_batch"])
        kind = DepositedBed if spec.get("deposited") else PouredBed
        # a pressed bed's atom type 3 is its lid (a periodic bed has no side walls): the plate's
        # material without adhesion, so that the lid's removal pulls no particle off the bed
        pressed = (spec.get("press") or {}).get("stress")
        lid = dataclasses.replace(self.bottom, name=f"{self.bottom.name}_lid", gamma=0.0) if pressed else None
        try:
            return kind(
                dataclasses.replace(self.material, d=pb.mean),
                lid or self.bottom,
                bottom=self.bottom if lid else None,
                particles=spec["particles"],
                width=spec["width"],
                depth=spec.get("depth") or spec["width"],
                size_sd=pb.sd / pb.mean,
                seed=spec.get("seed", 1),
                container="periodic",
                classes=self.f["pour"]["classes"],
                insert_fraction=self.f["pour"]["insert_fraction"],
            )
        except InputError as err:
            raise InputError(f"{self.where}: beds.{name}: {err}") from None

    def bed_run(self, variant: str, bed: str, root: str = "results/fouling") -> str:
        """The run record of the settled bed ``bed`` that variant ``variant``'s impacts use: the
        first variant's (``main`` first, then in config order) that settles it the same (the same
        settling parameters) and judges it at rest by the same or a stricter limit (a rest energy
        no higher than this variant's: a bed at rest by that limit is at rest by this one), so that
        variants which change only the impacts or the speeds settle their bed once (the reference of
        the size variants, the sintered bed's three)."""
        key, limit = self._bed_key(variant, bed), self.variant_study(variant).rest_energy
        for other in self.variants:
            if other == variant:
                break
            study = self.variant_study(other)
            if bed in study.beds and self._bed_key(other, bed) == key and study.rest_energy <= limit:
                return f"{root}/{other}/beds/{bed}/run/run.json"
        return f"{root}/{variant}/beds/{bed}/run/run.json"

    def _bed_key(self, variant: str, bed: str) -> str:
        return json.dumps(self.variant_study(variant).settling(bed).parameters(), sort_keys=True)

    @functools.cached_property
    def time_step(self) -> float:
        """dt_fraction of the Hertz contact time of two of the bed's smallest particles at ``dt_speed``
        [s] (one speed for every map, so that a variant that changes only the speeds settles the same
        bed, bit for bit; it settles it again, under its own name)."""
        small = dataclasses.replace(self.material, d=min(self.bed().diameters()))
        return self.f["dt_fraction"] * theory.hertz_contact_time(Pair(small, small), self.f["dt_speed"])

    def settling(self, name: str | None = None) -> Settling:
        """The settling of bed ``name`` (default: the study's), the same object each time."""
        memo = self.__dict__.setdefault("_settlings", {})
        if name not in memo:
            memo[name] = self._settling(name)
        return memo[name]

    def _settling(self, name: str | None = None) -> Settling:
        parked = self.incident(max(self.batches.values(), key=lambda b: b.mean).mean)
        return settling_from(
            self.f["law"],
            self.bed(name),
            parked,
            self.f["settle"],
            self.f["pour"],
            tangential=self.f["tangential"],
            spin=self.f["spin"],
            dt=self.time_step,
            rest_energy=self.rest_energy,
            friction_load=self.f["friction_load"],
            **self._press(name),
        )

    def _press(self, name: str | None) -> dict:
        """The press of bed ``name`` (its ``press.stress``; the lid's motion from ``fouling.press``), as
        :class:`Settling` fields; none for a bed that is not pressed."""
        stress = (self.f["beds"][name or self.f["bed"]].get("press") or {}).get("stress")
        if not stress:
            return {}
        p = self.f["press"]
        return {
            "press_stress": float(stress),
            "press_speed": p["speed"],
            "press_time": p["time"],
            "press_relax": p["relax"],
            "press_gain": p["gain"],
        }

    @property
    def rest_energy(self) -> float:
        """The settled bed is at rest below this kinetic energy [J]: ``settle.rest_fraction`` of the
        smallest incident kinetic energy of the map (the smallest batch's smallest diameter, mean -
        2.5 sd, at the lowest speed)."""
        b = min(self.batches.values(), key=lambda b: b.mean - TRUNCATION_SD * b.sd)
        m = self.incident(b.mean - TRUNCATION_SD * b.sd).mass
        return self.f["settle"]["rest_fraction"] * 0.5 * m * min(self.speeds) ** 2

    @property
    def classify_reach(self) -> float:
        """How far past touching the classification counts two particles as joined, as a fraction of
        r_i + r_j: 0 on a powdery bed; on a sintered one twice the stretch at which a neck of two mean
        bed particles breaks (delta_r of :func:`liggghts_inputs.physics.theory.neck_state`; necks between
        smaller particles stretch a little farther)."""
        if not self.neck_ratio:
            return 0.0
        mean = dataclasses.replace(self.material, d=self.bed().d)
        return 2.0 * theory.neck_state(Pair(mean, mean), self.neck_ratio)["delta_r"] / self.bed().d

    def ranks(self, name: str | None = None) -> int:
        """MPI ranks of the study's runs (config fouling.ranks), checked against the bed."""
        r = self.f.get("ranks", 1)
        try:
            self.bed(name).processor_grid(r)
        except InputError as err:
            raise InputError(f"{self.where}: ranks: {err}") from None
        return r


class _Impacts:
    """The study's incidents and impacts (a part of :class:`Study`)."""

    def incident(self, d: float) -> Material:
        m = self.incident_material
        return dataclasses.replace(m, name=f"{m.name}_incident", d=float(d))

    def batch(self, name: str) -> Batch:
        if name not in self.batches:
            raise InputError(
                f"{self.where}: batch {name!r}: not in fouling.batches (defined: {', '.join(self.batches)})"
            )
        return self.batches[name]

    def impact(self, batch: str, v, k, name: str | None = None) -> FoulingImpact:
        """Ensemble member ``k`` (1 .. ensemble) of ``batch`` at ``v`` m/s on bed ``name``."""
        b = self.batch(batch)
        where = f"{self.where}: impact {batch}/v{v}/k{k}"
        v = check_speed(v, self.cfg["max_speed"], where)
        try:
            k = int(k)
        except ValueError:
            raise InputError(f"{where}: member {k!r} is not a number") from None
        if not 1 <= k <= self.ensemble:
            raise InputError(f"{where}: member {k}: the ensemble counts 1 .. {self.ensemble}")
        st = self.settling(name)
        d = b.diameter(st.bed.seed, list(self.batches).index(batch), k)
        imp = self.f["impact"]
        layer = self.sinter_layer * st.bed.d if self.sinter_layer is not None else math.inf
        lateral = self.lateral(st.bed.seed, list(self.batches).index(batch), k, v)
        try:
            return FoulingImpact(
                settling=st,
                case=k,
                v=v,
                incident=self.incident(d),
                time_step=self.time_step,
                t_free=imp["t_free"],
                t_check=imp["t_check"],
                t_max=imp["t_max"],
                incident_every=imp["incident_every"],
                batch=batch,
                member=k,
                quiet_speed=self.quiet_speed(st),
                quiet_time=imp.get("quiet_time", 0.0),
                neck_ratio=self.neck_ratio,
                neck_layer=layer,
                lateral=lateral,
            )
        except InputError as err:
            raise InputError(f"{where}: {err}") from None

    def lateral(self, seed: int, index: int, k: int, v: float) -> tuple[float, float]:
        """Member k's horizontal velocity [m/s] at vertical speed ``v``: with ``incidence.spread_deg``
        s > 0, each component normal with standard deviation v tan(s), drawn from a generator seeded
        by (bed seed, batch index, k, 1) (so that the angle from the vertical has a Rayleigh
        distribution of mode s, and the map's speed stays the vertical one, as the thesis measures
        it); (0, 0) without."""
        spread = self.f["incidence"]["spread_deg"]
        if spread == 0:
            return (0.0, 0.0)
        vx, vy = v * math.tan(math.radians(spread)) * np.random.default_rng([seed, index, k, 1]).standard_normal(2)
        return (float(vx), float(vy))

    def quiet_speed(self, st) -> float:
        """The speed [m/s] below which an atom is at rest when a run ends early (fouling.impact
        quiet_fraction of sqrt(2 g rise d), the speed that lifts a cluster the classification's rise)."""
        rise = self.f["classify"]["rise"] * st.bed.d
        return self.f["impact"].get("quiet_fraction", 0.0) * math.sqrt(2.0 * st.gravity * rise)

    def members(self) -> range:
        return range(1, self.ensemble + 1)

    def impacts(self, root: str = "results/fouling") -> list[str]:
        """Every impact summary of this variant's regime map on its bed."""
        return [
            impact_path(self.variant, self.f["bed"], b, v, k, root)
            for b in self.map_batches
            for v in self.speeds
            for k in self.members()
        ]


class Study(_Beds, _Impacts):
    """The checked ``fouling`` section of the config (with the ``materials`` it names): the bed, its
    settling and every impact of the regime map. ``where`` says where a bad value is."""

    def __init__(self, cfg: dict, where: str = "config", variant: str = MAIN):
        self.cfg = cfg
        self.variant = variant
        self.f = cfg["fouling"]
        self.where = f"{where}: fouling" + (f".variants.{variant}" if variant != MAIN else "")
        #: the variants a study built on this one generates from a grid of its config (their names)
        self.generated: list[str] = []
        if variant == MAIN:
            grid = generated_variants(cfg, self.where)
            clash = sorted(set(grid) & set(self.f.get("variants", {})))
            if clash:
                raise InputError(f"{self.where}: variants {', '.join(clash)}: names a generated grid uses")
            self.f = {**self.f, "variants": {**self.f.get("variants", {}), **grid}}
            self.generated = list(grid)
        _check_physics(self)
        _check_materials(self)
        _check_batches(self, where)
        _check_runs(self)
        _check_names(self)
        _check_sinter(self)
        _check_beds(self)
        self._variants: dict[str, Study] = {}
        if variant == MAIN:  # every variant checked with the study
            for name in self.f.get("variants", {}):
                self.variant_study(name)

    def variant_study(self, name: str) -> Study:
        """The study of variant ``name`` (``fouling.variants``; ``main``: this one)."""
        if name == MAIN or name == self.variant:
            return self
        if name not in self._variants:
            variants = self.f.get("variants", {})
            if name not in variants:
                raise InputError(
                    f"{self.where}: variant {name!r}: not in fouling.variants (defined: {', '.join([MAIN, *variants])})"
                )
            changes = variants[name]["set"]
            bad = set(changes) - {"materials", "fouling"}
            if bad or "variants" in changes.get("fouling", {}):
                raise InputError(
                    f"{self.where}: variants.{name}.set: a variant changes materials and fouling "
                    f"keys only (not {', '.join(sorted(bad)) or 'fouling.variants'})"
                )
            cfg = merged(
                {"materials": self.cfg["materials"], "fouling": {k: v for k, v in self.f.items() if k != "variants"}},
                changes,
            )
            cfg["max_speed"] = self.cfg["max_speed"]
            self._variants[name] = Study(cfg, self.where.rsplit(": fouling", 1)[0], variant=name)
        return self._variants[name]

    @property
    def variants(self) -> list[str]:
        return [MAIN, *self.f.get("variants", {})]

    def table_variants(self) -> list[str]:
        """The variants of the fouling study's own variants table: every one that is not an entry of
        a study of its own (:data:`SUBSTUDIES`: their commands run them)."""
        own = {e for k in SUBSTUDIES for e in (self.f.get(k) or {}).get("entries", []) if e != MAIN}
        own.update(self.generated)
        return [v for v in self.variants if v not in own]


def generated_variants(cfg: dict, where: str) -> dict[str, dict]:
    """The variants the studies built on this one generate from grids of their config (the
    bed-history study's calibration plane: :func:`liggghts_inputs.studies.history.plane_variants`),
    as ``fouling.variants`` entries."""
    from liggghts_inputs.studies import history  # built on this module: imported when called

    return history.plane_variants(cfg, where)


def substudy_entries(study: Study, section: str) -> list[str]:
    """The entries of a study built on this one (:data:`SUBSTUDIES`, config ``fouling.<section>``):
    variants, and ``main`` for the configured study."""
    return list(study.f[section]["entries"])


def substudy_outcomes(study: Study, section: str) -> dict[str, str]:
    """Each entry's regime map (its every impact, classified)."""
    return {v: f"results/fouling/{v}/outcomes.csv" for v in substudy_entries(study, section)}


def substudy_labels(study: Study, section: str, main_label: str) -> dict[str, str]:
    """The entries' names in a table or a figure (a variant's label; ``main_label`` for main)."""
    entries = substudy_entries(study, section)
    return {v: (study.f["variants"][v].get("label", v) if v != MAIN else main_label) for v in entries}


def bed_path(variant: str, bed: str, root: str = "results/fouling") -> str:
    return f"{root}/{variant}/beds/{bed}/summary.json"


#: the thresholds located by bisection (postprocess/fouling_edges.py): edge -> (phenomenon, which end of
#: the speeds it was seen at); which runs they add is the plan's, so it lives here
EDGE_KINDS = {
    "removal_onset": ("removal", "lowest"),
    "bounce_low": ("bounce", "lowest"),
    "bounce_high": ("bounce", "highest"),
}


def edge_steps(speeds, width: float) -> int:
    """Bisections that narrow the widest bracket of neighbouring ``speeds`` to ``width``."""
    s = sorted(speeds)
    if len(s) < 2:
        return 0
    widest = max(b / a for a, b in zip(s, s[1:]))
    target = (1.0 + width) / (1.0 - width)
    return max(0, math.ceil(math.log2(math.log(widest) / math.log(target)))) if widest > target else 0


def bounce_impact(study: Study, choice: dict) -> FoulingImpact:
    """The impact the picture of a bounce reruns (``choice``: its variant, batch, speed and member,
    how long it ran, the picture's window and frames): as it ran, for its first ``window_s`` (or as
    long as it ran), with full-bed frames."""
    imp = study.variant_study(choice["variant"]).impact(choice["batch"], choice["v_mps"], choice["member"])
    t = min(choice["t_end_s"], choice["window_s"])
    return dataclasses.replace(imp, t_end=t, frame_every=t / choice["frames"], frame_until=t)


def edge_path(variant: str, step: int, root: str = "results/fouling") -> str:
    """The state of every edge of ``variant`` after bisection step ``step`` (postprocess/fouling_edges.py)."""
    return f"{root}/{variant}/edges/step{step}.json"


def impact_path(variant: str, bed: str, batch: str, v: float, k: int, root: str = "results/fouling") -> str:
    return f"{root}/{variant}/impacts/{bed}/{batch}/v{float(v):g}/k{int(k)}/summary.json"


def targets() -> list[str]:
    """What the fouling study makes (`make studies`; rules/fouling.smk, one rule each): the regime
    maps, the experiment's ranges beside them, the calibration, the variants, the sintered beds, the
    edges located and the picture of a bounce."""
    return [
        "results/figures/fouling_regimes.png",
        "results/figures/fouling_overview.png",
        "results/tables/fouling_regimes.csv",
        "results/tables/fouling_ranges.csv",
        "results/tables/fouling_removal_energy.csv",
        "results/tables/fouling_classification.csv",
        "results/tables/fouling_variants.csv",
        "results/tables/fouling_calibration.csv",
        "results/figures/fouling_removal.png",
        "results/figures/fouling_sintered.png",
        "results/tables/fouling_sintered.csv",
        "results/tables/fouling_edges.csv",
        "results/figures/fouling_edges.png",
        "results/figures/fouling_bounce.png",
        *kernel_targets(MAIN),
    ]


def kernel_targets(variant: str) -> list[str]:
    """The deposition kernel of a variant's map (rules/kernel.smk): its table, closed forms and figure,
    and its expectation over the configured flows."""
    return [
        f"results/tables/fouling_kernel_{variant}.csv",
        f"results/tables/fouling_kernel_{variant}.json",
        f"results/figures/fouling_kernel_{variant}.png",
        f"results/tables/fouling_flows_{variant}.csv",
        f"results/figures/fouling_flows_{variant}.png",
    ]
