"""Loading and checking the workflow configuration (config/config.yaml): the config turned into runs.

The JSON schema (config/schema.yaml) checks types and fills defaults; this
module adds the physical checks (thesis eqs 4.8-4.20, Appendix C; docs/decisions.md) and turns config entries and result
paths into :class:`~liggghts_inputs.physics.materials.Material`,
:class:`~liggghts_inputs.physics.materials.Pair`, :class:`~liggghts_inputs.runs.collision.Collision`,
:class:`~liggghts_inputs.runs.impact.Settling` and :class:`~liggghts_inputs.runs.impact.Impact`
plans. Every problem raises :class:`~liggghts_inputs.physics.materials.InputError` naming
the config key, before any run starts.

Every run has a run directory, ``<target>/run/`` (the simulation job's output: dumps, log,
``run.json``), and its summary beside it, ``<target>/summary.json`` (the analysis job's).
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import json
import math
import re
from pathlib import Path

import jsonschema
import yaml

from liggghts_inputs.beds import LABEL as BED_LABEL
from liggghts_inputs.beds import Bed, PouredBed
from liggghts_inputs.physics.materials import NAME_RE, InputError, Material, Pair
from liggghts_inputs.runs.collision import LAWS, STOCK_LAWS, Collision
from liggghts_inputs.runs.impact import MAX_SETTLED_KINETIC_ENERGY, Impact, Settling, settling_from

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = ROOT / "config" / "schema.yaml"
CONFIG = ROOT / "config" / "config.yaml"
#: the config in parts, merged in this order into one (the Snakefile's configfile directives too):
#: the thesis's study, the gap ledger, the fouling study
CONFIG_PARTS = (CONFIG, ROOT / "config" / "ledger.yaml", ROOT / "config" / "fouling.yaml")
#: the part each section is in (every other section: config/config.yaml)
SECTION_PART = {"ledger": CONFIG_PARTS[1], "fouling": CONFIG_PARTS[2]}


def part(section: str, overlays=()) -> str:
    """The config file an error about ``section`` names: the last of ``overlays`` (a user's
    --configfile) that sets the section, over the package's part that holds it."""
    home = SECTION_PART.get(section, CONFIG)
    home = str(home.relative_to(ROOT)) if home.is_relative_to(ROOT) else str(home)
    for path in reversed([Path(o) for o in overlays]):
        try:
            if section in (yaml.safe_load(path.read_text()) or {}):
                return f"{path} (over {home})"
        except (OSError, yaml.YAMLError):
            continue
    return home


#: the two kinds of single collision, as they appear in result paths
KINDS = ("sphere-sphere", "sphere-wall")


def _with_defaults(validator_class):
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for name, sub in properties.items():
                if "default" in sub and name not in instance:
                    instance[name] = copy.deepcopy(sub["default"])
        yield from validate_properties(validator, properties, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


def load(paths=CONFIG_PARTS, overrides: dict | None = None) -> dict:
    """Read the config (a file, or parts merged in order as Snakemake merges config files: maps key
    by key), apply ``overrides`` (top-level keys), check it, fill defaults."""
    paths = [Path(paths)] if isinstance(paths, (str, Path)) else [Path(p) for p in paths]
    cfg: dict = {}
    for path in paths:
        with open(path) as fh:
            cfg = merged(cfg, yaml.safe_load(fh) or {})
    cfg.update(overrides or {})
    return validate(cfg, where=str(paths[0]) if len(paths) == 1 else str(paths[0].parent))


def validate(cfg: dict, where: str = "config") -> dict:
    """Schema check with defaults, then :class:`Settings` checks; returns ``cfg``."""
    Settings(schema_checked(cfg, where), where)
    return cfg


@functools.lru_cache(maxsize=1)
def _validator():
    with open(SCHEMA) as fh:
        schema = yaml.safe_load(fh)
    return _with_defaults(jsonschema.Draft202012Validator)(schema)


def schema_checked(cfg: dict, where: str = "config") -> dict:
    """The JSON schema's check of ``cfg``, filling its defaults in; returns ``cfg``."""
    validator = _validator()
    errors = sorted(validator.iter_errors(cfg), key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        key = ".".join(str(p) for p in e.path) or "(top level)"
        raise InputError(f"{where}: {key}: {e.message}")
    return cfg


class Materials:
    """The config's materials and pairs of them, looked up by name and checked (a part of
    :class:`Settings`)."""

    def is_wall_pair(self, label: str) -> bool:
        """Whether pair label "a-b" names a sphere and a wall (b has no diameter)."""
        parts = label.split("-")
        return len(parts) == 2 and parts[1] in self.materials and self.materials[parts[1]].d is None

    def material(self, name: str, where: str = "") -> Material:
        if not NAME_RE.match(name):
            raise InputError(
                f"{self.where}: {where or 'material'}: {name!r} is not a valid material name "
                "(letters, digits and '_' only)"
            )
        try:
            return self.materials[name]
        except KeyError:
            raise InputError(
                f"{self.where}: {where or 'material'}: unknown material {name!r} "
                f"(defined: {', '.join(sorted(self.materials)) or 'none'})"
            ) from None

    def pair(self, label: str, wall: bool = False, where: str = "") -> Pair:
        """'a-b' -> Pair; with ``wall`` the second body is a plane wall of material b."""
        parts = label.split("-")
        if len(parts) != 2:
            raise InputError(f"{self.where}: {where or 'pair'}: {label!r} is not two material names joined by '-'")
        a, b = (self.material(p, where) for p in parts)
        override = self.cfg["friction_pairs"].get(label, self.cfg["friction_pairs"].get(f"{b.name}-{a.name}"))
        try:
            return Pair(a, b, wall=wall, mu_override=override)
        except InputError as err:
            raise InputError(f"{self.where}: {where or 'pair'} {label!r}: {err}") from None

    def speed(self, v, where: str) -> float:
        """The impact speed ``v`` [m/s] a target or a config list names, checked: a number in
        (0, max_speed]."""
        return check_speed(v, self.cfg["max_speed"], f"{self.where}: {where}")


class StockRestitution:
    """The stock laws' coefficients of restitution: configured, or calibrated on the thesis law's
    own collisions at restitution_reference_speed (a part of :class:`Settings`)."""

    #: atom-type index pairs that touch: single collisions (sphere-sphere, sphere-wall), a settling bed
    #: (bed-bed, bed-walls) and an impact (also incident-bed, incident-walls); types as in the decks
    PAIRS = {
        "sphere-sphere": [(0, 1)],
        "sphere-wall": [(0, 2)],
        "settle": [(0, 0), (0, 2), (0, 3)],
        "impact": [(0, 0), (0, 2), (0, 3), (0, 1), (1, 2), (1, 3)],
    }

    def _check_restitution(self):
        where, mode = self.where, self.cfg["stock_restitution"]
        if isinstance(mode, str):
            if mode != "calibrated":
                raise InputError(f"{where}: stock_restitution = {mode!r}: 'calibrated', a number or a map of pairs")
        elif isinstance(mode, dict):
            for label, e in mode.items():
                self.pair(label, wall=self.is_wall_pair(label), where=f"stock_restitution.{label}")
                if not 0.0 < e <= 1.0:
                    raise InputError(f"{where}: stock_restitution.{label} = {e}: must lie in (0, 1]")
        elif not 0.0 < mode <= 1.0:
            raise InputError(f"{where}: stock_restitution = {mode}: must lie in (0, 1]")
        if not self.cfg["restitution_reference_speed"] > 0:
            raise InputError(f"{where}: restitution_reference_speed must be > 0")

    def calibration_pair(self, a: Material, b: Material):
        """(kind, 'a-b') of the thesis-law collision that calibrates the pair; None for two walls."""
        if a.d is None and b.d is None:
            return None
        if a.d is None or b.d is None:
            sphere, wall = (a, b) if b.d is None else (b, a)
            return "sphere-wall", f"{sphere.name}-{wall.name}"
        first, second = sorted((a.name, b.name))
        return "sphere-sphere", f"{first}-{second}"

    def calibration_path(self, a: Material, b: Material) -> str | None:
        """The run record of the thesis-law collision whose restitution the stock laws take for the
        pair (the restitution the deck printed: a simulation output, so no analysis is needed)."""
        cp = self.calibration_pair(a, b)
        return (
            None
            if cp is None
            else run_record_path(collision_path("gaebler", cp[0], cp[1], self.cfg["restitution_reference_speed"]))
        )

    def calibration_targets(self, law: str, types, pairs) -> list[str]:
        """The thesis-law collisions a stock-law run with these atom types reads its restitutions from."""
        if law not in STOCK_LAWS or self.cfg["stock_restitution"] != "calibrated":
            return []
        return sorted({self.calibration_path(types[i], types[j]) for i, j in pairs} - {None})

    def restitution_for(self, law: str, types, pairs, resolve: bool = True, root: Path = Path(".")):
        """Restitution per pair of atom types for a run: 1 for the thesis law (unused); for a stock law
        the configured number, the pair's entry of the configured map, or (calibrated) the thesis law's
        two-particle restitution at restitution_reference_speed, read from that collision's run
        record under ``root``; pairs that never touch get 1. ``resolve=False`` gives a placeholder (the
        Snakemake DAG is built before the calibrations run)."""
        mode = self.cfg["stock_restitution"]
        if law not in STOCK_LAWS:
            return 1.0
        if isinstance(mode, (int, float)) and not isinstance(mode, bool):
            return float(mode)
        n = len(types)
        mat = [[1.0] * n for _ in range(n)]
        for i, j in pairs:
            a, b = types[i], types[j]
            if isinstance(mode, dict):
                e = mode.get(f"{a.name}-{b.name}", mode.get(f"{b.name}-{a.name}"))
                if e is None:
                    raise InputError(
                        f"{self.where}: stock law {law!r} needs a restitution for the pair "
                        f"{a.name}-{b.name} (stock_restitution has none)"
                    )
            elif not resolve:
                e = 1.0
            else:
                path = Path(root) / self.calibration_path(a, b)
                if not path.exists():
                    raise InputError(
                        f"{self.where}: stock law {law!r}: the calibration {path} (thesis law at "
                        f"{self.cfg['restitution_reference_speed']} m/s) has not been run"
                    )
                e = json.loads(path.read_text())["engine"]["restitution"]
                if not (e and 0.0 < e <= 1.0):
                    raise InputError(
                        f"{self.where}: calibration {path}: restitution {e} is not in (0, 1] "
                        "(the pair sticks at the reference speed): give stock_restitution a number"
                    )
            mat[i][j] = mat[j][i] = float(e)
        return tuple(tuple(r) for r in mat)


class BedNames:
    """The thesis's beds by name: the labels the config gives them, the bed a label names, and the
    MPI ranks of its runs (a part of :class:`Settings`)."""

    def bed_label(
        self, layers: int, width: int | None = None, bottom: str | None = None, seed: int | None = None
    ) -> str:
        """'nylon-42x1x9': bed material, particles per odd layer, layers, then the configured
        imperfections ('-sd<s>-jitter<j>-seed<k>', beds.imperfect; its first seed unless ``seed``),
        container ('-gap<g>', beds.gap) and bottom ('-on-<bottom>'; ``bottom`` or beds.bottom)."""
        b = self.cfg["beds"]
        lab = f"{b['material']}-{width or b['width']}x1x{layers}"
        imp = b["imperfect"]
        if imp["size_sd"] or imp["jitter"]:
            lab += f"-sd{float(imp['size_sd']):g}" if imp["size_sd"] else ""
            lab += f"-jitter{float(imp['jitter']):g}" if imp["jitter"] else ""
            seed = imp["seeds"][0] if seed is None else seed
            lab += f"-seed{seed}" if seed != 1 else ""
        if b["gap"] is not None:
            lab += f"-gap{float(b['gap']):g}"
        bottom = bottom if bottom is not None else b["bottom"]
        return lab if bottom in (None, b["wall"]) else f"{lab}-on-{bottom}"

    def bed_labels(self, layers: int) -> list[str]:
        """The configured beds of ``layers`` layers: one, or an ensemble of imperfect lattices (one per
        seed of beds.imperfect)."""
        imp = self.cfg["beds"]["imperfect"]
        if not (imp["size_sd"] or imp["jitter"]):
            return [self.bed_label(layers)]
        return [self.bed_label(layers, seed=k) for k in imp["seeds"]]

    def bed(self, label: str) -> Bed | PouredBed:
        """The bed a result path names (:data:`liggghts_inputs.beds.LABEL`)."""
        beds = self.__dict__.setdefault("_beds", {})
        if label not in beds:
            beds[label] = self._bed(label)
        return beds[label]

    def _bed(self, label: str) -> Bed | PouredBed:
        m = BED_LABEL.match(label)
        if not m:
            raise InputError(
                f"{self.where}: bed {label!r} is not <material>-<width>x<depth>x<layers>[-rect]"
                "[-sd<s>][-jitter<j>][-seed<k>][-periodic|-gap<g>][-on-<bottom>] "
                "or <material>-poured<particles>-<width>x<depth>"
                "[-sd<s>][-seed<k>][-periodic|-gap<g>][-on-<bottom>]"
            )
        g = m.groupdict()
        mat = self.material(g["material"], where=f"bed {label}")
        wall = self.material(self.cfg["beds"]["wall"], where="beds.wall")
        bottom = self.material(g["bottom"], where=f"bed {label}: bottom") if g["bottom"] else None
        if bottom is not None and bottom.d is not None:
            raise InputError(
                f"{self.where}: bed {label}: bottom {bottom.name!r} is a particle material "
                "(it has a diameter d); a bottom needs d: null"
            )
        cont = g["container"] or ""
        container = "periodic" if cont == "-periodic" else ("gap" if cont.startswith("-gap") else "walls")
        gap = float(g["gap"]) if g["gap"] else None
        try:
            if g["particles"] is not None:
                pour = self.cfg["beds"]["pour"]
                return PouredBed(
                    mat,
                    wall,
                    particles=int(g["particles"]),
                    width=int(g["pwidth"]),
                    depth=int(g["pdepth"]),
                    size_sd=float(g["sd"] or 0.0),
                    seed=int(g["seed"] or 1),
                    bottom=bottom,
                    container=container,
                    gap=gap,
                    classes=pour["classes"],
                    insert_fraction=pour["insert_fraction"],
                )
            return Bed(
                mat,
                wall,
                layers=int(g["layers"]),
                width=int(g["width"]),
                depth=int(g["depth"]),
                stacking="rectangular" if g["rect"] else "orthorhombic",
                bottom=bottom,
                container=container,
                gap=gap,
                size_sd=float(g["lsd"] or 0.0),
                jitter=float(g["jitter"] or 0.0),
                seed=int(g["lseed"] or 1),
            )
        except InputError as err:
            raise InputError(f"{self.where}: {err}") from None

    def ranks_for(self, label: str) -> int:
        """MPI ranks of a bed's runs (settling, impacts, sequences): ``mpi.beds[label]`` if given, else
        one rank per ``mpi.particles_per_rank`` particles (0: off) up to ``mpi.max_ranks``, else
        ``mpi.ranks``. Checked against the bed: too many ranks for its width is an error."""
        m = self.cfg["mpi"]
        bed = self.bed(label)
        if label in m["beds"]:
            ranks, where = m["beds"][label], f"mpi.beds.{label}"
        elif m["particles_per_rank"] > 0:
            ranks = min(m["max_ranks"], max(m["ranks"], math.ceil(bed.n_particles / m["particles_per_rank"])))
            where = "mpi.particles_per_rank"
        else:
            ranks, where = m["ranks"], "mpi.ranks"
        try:
            bed.processor_grid(ranks)
        except InputError as err:
            raise InputError(f"{self.where}: {where}: {err}") from None
        return ranks

    def _check_mpi(self):
        """Every bed the config names a rank count for must exist and be splittable into that many."""
        m = self.cfg["mpi"]
        for label in m["beds"]:
            self.ranks_for(label)
        if m["particles_per_rank"] < 0:
            raise InputError(f"{self.where}: mpi.particles_per_rank = {m['particles_per_rank']}: must be >= 0 (0: off)")


# long: every run of the thesis's study and the ledger from one config; the parts it shares are its bases
class Settings(Materials, StockRestitution, BedNames):
    """The checked configuration of the thesis's study, with the runs a target path names (a
    collision, an oblique collision, a settling, an impact) and the gap ledger's entries."""

    def __init__(self, cfg: dict, where: str = "config"):
        self.cfg = cfg
        self.where = where
        self.materials: dict[str, Material] = {}
        for name, props in cfg.get("materials", {}).items():
            try:
                self.materials[name] = Material(name=name, **props)
            except InputError as err:
                raise InputError(f"{where}: materials.{name}: {err}") from None
        self._check_restitution()
        _check_sections(self)
        _check_beds(self)
        self._check_mpi()
        _check_oblique(self)
        self._entries: dict[str, Settings] = {}
        for name in cfg.get("ledger", {}).get("entries", {}):
            self.entry(name)

    def entry(self, name: str) -> Settings:
        """The settings of ledger entry ``name``: this config with the entry's ``set`` merged into it
        (:func:`merged`), checked as a whole; an entry's bad change is reported with its name."""
        if name not in self._entries:
            entries = self.cfg["ledger"]["entries"]
            where = f"{part('ledger')}: ledger.entries.{name}"
            if name not in entries:
                raise InputError(
                    f"{self.where}: ledger entry {name!r}: not in ledger.entries "
                    f"(defined: {', '.join(entries) or 'none'})"
                )
            changes = entries[name]["set"]
            if "ledger" in changes:
                raise InputError(f"{where}.set: an entry cannot change the ledger itself")
            cfg = merged({k: v for k, v in self.cfg.items() if k != "ledger"}, changes)
            settings = Settings(schema_checked(cfg, where=where), where)
            led = self.cfg["ledger"]
            for n in led["layers"]:
                for label in settings.bed_labels(n):
                    for c in led["cases"]:
                        try:
                            settings.impact(
                                "gaebler", label, settings.cfg["beds"]["incident"], c, led["speeds"][0], resolve=False
                            )
                        except InputError as err:
                            raise InputError(f"{where}: {err}") from None
            self._entries[name] = settings
        return self._entries[name]

    def collision(self, law: str, kind: str, a: str, b: str, v: float, resolve: bool = True) -> Collision:
        """The collision a result path names: results/collisions/{law}/{kind}/{a}-{b}/v{v}."""
        where = f"collision {law}/{kind}/{a}-{b}/v{v}"
        v = self.speed(v, where)
        if law not in LAWS:
            raise InputError(f"{where}: unknown contact law {law!r} (known: {', '.join(LAWS)})")
        if kind not in KINDS:
            raise InputError(f"{where}: unknown kind {kind!r} (known: {', '.join(KINDS)})")
        pair = self.pair(f"{a}-{b}", wall=(kind == "sphere-wall"), where=where)
        try:
            col = Collision(
                law=law,
                pair=pair,
                v=float(v),
                spin=self.cfg["spin"],
                dt_fraction=self.cfg["dt_fraction"],
                tangential=self.cfg["tangential"],
                characteristic_velocity=self.cfg["hooke_characteristic_velocity"],
            )
            return dataclasses.replace(
                col, restitution=self.restitution_for(law, col.types(), self.PAIRS[kind], resolve=resolve)
            )
        except InputError as err:
            raise InputError(f"{where}: {err}") from None

    def oblique(self, law: str, kind: str, a: str, b: str, v, theta, resolve: bool = True) -> Collision:
        """The oblique collision a result path names, results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{deg}:
        speed v at theta degrees from the contact normal (normal v cos theta, tangential v sin theta),
        spin and friction as configured."""
        where = f"oblique collision {law}/{kind}/{a}-{b}/v{v}/theta{theta}"
        check_target_number("theta", theta, f"{self.where}: {where}")
        try:
            theta = float(theta)
        except ValueError:
            raise InputError(f"{self.where}: {where}: theta {theta!r} is not a number of degrees") from None
        if not 0.0 <= theta < 90.0:
            raise InputError(
                f"{self.where}: {where}: theta = {theta:g} deg: the incidence angle from the normal must lie in [0, 90)"
            )
        col = self.collision(law, kind, a, b, v, resolve=resolve)
        speed = float(v)
        return dataclasses.replace(
            col, v=speed * math.cos(math.radians(theta)), vt=speed * math.sin(math.radians(theta))
        )

    def settling(self, law: str, label: str, resolve: bool = True) -> Settling:
        if law not in LAWS:
            raise InputError(f"{self.where}: bed {label}: unknown contact law {law!r} (known: {', '.join(LAWS)})")
        beds = self.cfg["beds"]
        bed, parked = self.bed(label), self.material(beds["incident"])
        rest = self.restitution_for(law, bed.atom_types(parked), self.PAIRS["settle"], resolve=resolve)
        return settling_from(
            law,
            bed,
            parked,
            beds["settle"],
            beds["pour"],
            preparation=beds["preparation"],
            tangential=self.cfg["tangential"],
            spin=self.cfg["spin"],
            restitution=rest,
            characteristic_velocity=self.cfg["hooke_characteristic_velocity"],
        )

    def impact(
        self, law: str, label: str, incident: str, case, v, sequence: str | None = None, resolve: bool = True
    ) -> Impact:
        """The impact a result path names: results/impacts/{law}/{bed}/{incident}/case{case}/v{v}."""
        where = f"impact {law}/{label}/{incident}/case{case}/v{v}"
        v = self.speed(v, where)
        check_target_number("case", case, f"{self.where}: {where}")
        imp = self.cfg["impacts"]
        extra = {}
        if sequence is not None:
            if sequence not in self.cfg["sequences"]:
                raise InputError(
                    f"{self.where}: {where}: unknown sequence {sequence!r} "
                    f"(defined: {', '.join(self.cfg['sequences'])})"
                )
            seq = self.cfg["sequences"][sequence]
            extra = {
                "t_end": seq["until"],
                "frame_every": seq["every"],
                "frame_until": seq["until"],
                "contacts": bool(seq.get("contacts", False)),
            }
        projectile = self.material(incident, where=where)
        try:
            settling = self.settling(law, label, resolve=resolve)
            rest = self.restitution_for(law, settling.bed.atom_types(projectile), self.PAIRS["impact"], resolve=resolve)
            points = imp["points"]  # YAML may give the keys as numbers or as strings
            point = points.get(str(int(case)), points.get(int(case))) if isinstance(settling.bed, PouredBed) else None
            return Impact(
                settling=settling,
                case=int(case),
                v=float(v),
                incident=projectile,
                restitution=rest,
                dt_fraction=imp["dt_fraction"],
                t_free=imp["t_free"],
                t_check=imp["t_check"],
                free_every=imp["free_every"],
                keep_every=imp["keep_every"],
                rebound=(imp["rebound"]["separation"], imp["rebound"]["component"]),
                point=tuple(point) if point is not None else None,
                **extra,
            )
        except (InputError, ValueError) as err:
            raise InputError(f"{self.where}: {where}: {err}") from None


def _check_sections(settings: Settings) -> None:
    """The time step, the friction overrides, the collisions and the comparison."""
    where = settings.where
    if not 0.0 < settings.cfg["dt_fraction"] <= 0.05:
        raise InputError(
            f"{where}: dt_fraction = {settings.cfg['dt_fraction']}: must lie in (0, 0.05] "
            "(a time step of at most a twentieth of the Hertz contact time)"
        )
    for label, mu in settings.cfg["friction_pairs"].items():
        settings.pair(label, where=f"friction_pairs.{label}")
        if not mu >= 0:
            raise InputError(f"{where}: friction_pairs.{label} = {mu}: must be >= 0")
    col = settings.cfg["collisions"]
    for key in ("contact_time_pairs", "restitution_pairs"):
        for i, label in enumerate(col[key]):
            settings.pair(label, where=f"collisions.{key}[{i}]")
    settings.pair(col["energy_pair"], where="collisions.energy_pair")
    for key in ("speeds", "restitution_speeds", "energy_speeds"):
        for i, v in enumerate(col[key]):
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"{where}: collisions.{key}[{i}] = {v}: an impact speed must be > 0")
    comp = settings.cfg["comparison"]
    for i, label in enumerate(comp["restitution_pairs"]):
        settings.pair(label, wall=settings.is_wall_pair(label), where=f"comparison.restitution_pairs[{i}]")
    for i, law in enumerate(comp["laws"]):
        if law not in LAWS:
            raise InputError(f"{where}: comparison.laws[{i}]: unknown contact law {law!r}")


def _check_oblique(settings: Settings) -> None:
    """Every oblique collision the config names."""
    where = settings.where
    ob = settings.cfg.get("oblique")
    if ob:
        for kind, pairs in ob["pairs"].items():
            for i, label in enumerate(pairs):
                a, b = label.split("-")
                for law in ob["laws"]:
                    for th in ob["angles"]:
                        try:
                            settings.oblique(law, kind, a, b, ob["v"], th, resolve=False)
                        except InputError as err:
                            raise InputError(f"{where}: oblique.pairs.{kind}[{i}]: {err}") from None


def _check_beds(settings: Settings) -> None:
    """The beds', the impacts' and the sequences' settings, then the runs they name."""
    where = settings.where
    beds, imp = settings.cfg["beds"], settings.cfg["impacts"]
    for key in ("material", "wall", "incident"):
        settings.material(beds[key], where=f"beds.{key}")
    imperfect = beds["imperfect"]
    for key, top in (("size_sd", 0.1), ("jitter", 1.0)):
        if not (math.isfinite(imperfect[key]) and 0.0 <= imperfect[key] <= top):
            raise InputError(
                f"{where}: beds.imperfect.{key} = {imperfect[key]}: a tolerance is a fraction of "
                f"the diameter in [0, {top:g}] (0: none)"
            )
    if len(set(imperfect["seeds"])) != len(imperfect["seeds"]):
        raise InputError(f"{where}: beds.imperfect.seeds = {imperfect['seeds']}: every seed once (each is one bed)")
    if beds["gap"] is not None and not (math.isfinite(beds["gap"]) and beds["gap"] >= 1.0):
        raise InputError(
            f"{where}: beds.gap = {beds['gap']}: the front and back walls must stand at least one "
            "particle diameter apart (the experiment's: a little more than one, thesis 3.2.1)"
        )
    if beds["bottom"] is not None and settings.material(beds["bottom"], where="beds.bottom").d is not None:
        raise InputError(
            f"{where}: beds.bottom = {beds['bottom']!r}: a particle material (it has a diameter "
            "d); a bottom needs d: null"
        )
    for i, n in enumerate(beds["layers"]):
        if n < 1:
            raise InputError(f"{where}: beds.layers[{i}] = {n}: a bed needs at least one layer")
    for i, law in enumerate(beds["laws"]):
        if law not in LAWS:
            raise InputError(f"{where}: beds.laws[{i}]: unknown contact law {law!r}")
    for key, val in beds["settle"].items():
        if key == "until_rest":
            if not 0 <= val < MAX_SETTLED_KINETIC_ENERGY:
                raise InputError(
                    f"{where}: beds.settle.until_rest = {val}: must be >= 0 (0: off) and below the "
                    f"settled bed's rest ({MAX_SETTLED_KINETIC_ENERGY} N m g d)"
                )
        elif not val > 0:
            raise InputError(f"{where}: beds.settle.{key} = {val}: must be > 0")
    for i, c in enumerate(imp["cases"]):
        if c not in (1, 2, 3):
            raise InputError(f"{where}: impacts.cases[{i}] = {c}: the thesis's impact cases are 1, 2 and 3")
    for i, v in enumerate(imp["speeds"]):
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"{where}: impacts.speeds[{i}] = {v}: an impact speed must be > 0")
    if not 0 < imp["dt_fraction"] <= 0.05:
        raise InputError(
            f"{where}: impacts.dt_fraction = {imp['dt_fraction']}: must lie in (0, 0.05] "
            "(a time step of at most a twentieth of the contact time)"
        )
    for key in ("t_free", "t_check"):
        if not imp[key] > 0:
            raise InputError(f"{where}: impacts.{key} = {imp[key]}: must be > 0")
    for name, seq in settings.cfg["sequences"].items():
        if not (seq["every"] >= 0 and seq["until"] > 0 and seq["until"] >= seq["every"]):
            raise InputError(f"{where}: sequences.{name}: need 0 <= every <= until and until > 0")
    _check_bed_runs(settings)


def _check_bed_runs(settings: Settings) -> None:
    """Every bed run the thesis's study names can be built: each case on each bed height, the steel
    bed, the bare and the compliant bottoms, the 3D bed."""
    where = settings.where
    beds, imp = settings.cfg["beds"], settings.cfg["impacts"]
    for n in beds["layers"]:
        for c in imp["cases"]:
            try:
                settings.bed(settings.bed_label(n)).impact_point(c, settings.materials[beds["incident"]])
            except InputError as err:
                raise InputError(f"{where}: beds/impacts: {err}") from None
    sb = settings.cfg["steel_bed"]
    settings.impact(sb["laws"][0] if sb["laws"] else "gaebler", sb["bed"], sb["incident"], 1, sb["v"])
    bare = settings.cfg["bottom"]["bare"]
    for v in bare["speeds"]:
        settings.collision(settings.cfg["laws"][0], "sphere-wall", bare["incident"], bare["wall"], v)
    b3 = settings.cfg["figures"]["bed3d"]
    settings.impact(b3["law"], b3["bed"], b3["incident"], b3["case"], b3["v"], sequence=b3["sequence"], resolve=False)
    comp = settings.cfg["bottom"]["compliant"]
    for i, name in enumerate(comp["bottoms"]):
        settings.material(name, where=f"bottom.compliant.bottoms[{i}]")
        settings.impact(
            "gaebler", settings.bed_label(comp["layers"], bottom=name), beds["incident"], comp["case"], comp["v"]
        )


#: how a target path writes each number it names (the wildcard, what it is, its grammar, valid names);
#: the workflow's wildcard constraints let any name through, so that one that is not a number gets
#: this error and not Snakemake's "No rule to produce"
_DECIMAL = re.compile(r"-?[0-9]+(\.[0-9]+)?")
_INTEGER = re.compile(r"-?[0-9]+")
TARGET_NUMBERS = {
    "v": ("an impact speed in m/s", _DECIMAL, "v0.5, v4.5 or v12"),
    "theta": ("an incidence angle in degrees", _DECIMAL, "theta0, theta22.5 or theta60"),
    "case": ("an impact case", _INTEGER, "case1, case2 or case3"),
    "spin": ("the spin switch", re.compile("[01]"), "spin0 (off) or spin1 (on)"),
    "step": ("a step of the bisection", _INTEGER, "step0 or step3"),
}


def check_target_number(key: str, token, where: str) -> str:
    """``token``, the number a target path names after ``key`` (v, theta, case, spin, step: see
    :data:`TARGET_NUMBERS`), as written there; an InputError that says what a valid name looks like
    if it is not one (``vabc``, ``vnan``, ``v1e-30``). A number (not a string) passes as it is."""
    if not isinstance(token, str):
        return token
    what, grammar, examples = TARGET_NUMBERS[key]
    if not grammar.fullmatch(token):
        raise InputError(
            f"{where}: {key}{token!s} does not name {what}: a target writes it as a plain decimal "
            f"number, as in {examples}"
        )
    return token


def check_speed(v, limit: float, where: str) -> float:
    """``v`` as an impact speed [m/s]: a finite number in (0, ``limit``] (config max_speed), or an
    InputError that names the bound and ``where`` it was asked for; a speed a target names (a string)
    must be written as a decimal number (:func:`check_target_number`)."""
    check_target_number("v", v, where)
    try:
        speed = float(v)
    except (TypeError, ValueError):
        raise InputError(f"{where}: impact speed {v!r} is not a number of m/s") from None
    if not (math.isfinite(speed) and 0.0 < speed <= limit):
        raise InputError(
            f"{where}: impact speed {v} m/s: must lie in (0, {limit:g}] m/s (config max_speed = {limit:g})"
        )
    return speed


def merged(base: dict, changes: dict) -> dict:
    """``base`` with ``changes`` merged in: maps key by key (recursively), everything else replaced;
    ``base`` is not modified."""
    out = copy.deepcopy(base)
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def speed_token(v: float) -> str:
    """Speed as it appears in a path: 1.0 -> '1', 1.5 -> '1.5'."""
    return f"{float(v):g}"


def run_record_path(summary_path: str) -> str:
    """The run record (``run/run.json``) of the run a summary path names."""
    return str(Path(summary_path).parent / "run" / "run.json")


def collision_path(law: str, kind: str, pair_label: str, v: float) -> str:
    """results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json"""
    return f"results/collisions/{law}/{kind}/{pair_label}/v{speed_token(v)}/summary.json"


def oblique_path(law: str, kind: str, pair_label: str, v: float, theta: float) -> str:
    """results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{deg}/summary.json"""
    return f"results/oblique/{law}/{kind}/{pair_label}/v{speed_token(v)}/theta{speed_token(theta)}/summary.json"


def bed_path(law: str, label: str) -> str:
    """results/beds/{law}/{bed}/summary.json (its run directory run/ holds bed.restart)"""
    return f"results/beds/{law}/{label}/summary.json"


def impact_path(law: str, label: str, incident: str, case: int, v: float) -> str:
    """results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/summary.json"""
    return f"results/impacts/{law}/{label}/{incident}/case{case}/v{speed_token(v)}/summary.json"


def sequence_path(law: str, label: str, incident: str, case: int, v: float, seq: str) -> str:
    """results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json (its run directory
    run/ holds dump.frames.gz)"""
    return f"results/sequences/{law}/{label}/{incident}/case{case}/v{speed_token(v)}/{seq}/summary.json"
