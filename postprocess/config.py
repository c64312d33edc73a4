"""Loading and checking the workflow configuration (config/config.yaml).

The JSON schema (config/schema.yaml) checks types and fills defaults; this
module adds the physical checks (SPEC 1-2) and turns config entries into
:class:`~postprocess.materials.Material`, :class:`~postprocess.materials.Pair`
and :class:`~postprocess.collision.Collision` objects. Every problem raises
:class:`~postprocess.materials.InputError` naming the config key.
"""
from __future__ import annotations

import copy
import math
from pathlib import Path

import jsonschema
import yaml

import re

from .bed import Bed
from .collision import Collision, LAWS
from .impact import Impact, Settling
from .materials import InputError, Material, NAME_RE, Pair

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = ROOT / "config" / "schema.yaml"
CONFIG = ROOT / "config" / "config.yaml"

#: a bed in a result path: <material>-<particles per odd layer>x1x<layers>[-rect][-on-<bottom>]
BED_LABEL = re.compile(r"^([A-Za-z][A-Za-z0-9_]*)-([0-9]+)x1x([0-9]+)(-rect)?(?:-on-([A-Za-z][A-Za-z0-9_]*))?$")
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


def load(path: str | Path = CONFIG, overrides: dict | None = None) -> dict:
    """Read a config file, apply ``overrides`` (top-level keys), check it, fill defaults."""
    path = Path(path)
    with open(path) as fh:
        cfg = yaml.safe_load(fh) or {}
    cfg.update(overrides or {})
    return validate(cfg, where=str(path))


def validate(cfg: dict, where: str = "config") -> dict:
    """Schema check with defaults, then :class:`Settings` checks; returns ``cfg``."""
    with open(SCHEMA) as fh:
        schema = yaml.safe_load(fh)
    validator = _with_defaults(jsonschema.Draft202012Validator)(schema)
    errors = sorted(validator.iter_errors(cfg), key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        key = ".".join(str(p) for p in e.path) or "(top level)"
        raise InputError(f"{where}: {key}: {e.message}")
    Settings(cfg, where)
    return cfg


class Settings:
    """The checked configuration, with the objects the workflow runs."""

    def __init__(self, cfg: dict, where: str = "config"):
        self.cfg = cfg
        self.where = where
        self.materials: dict[str, Material] = {}
        for name, props in cfg.get("materials", {}).items():
            try:
                self.materials[name] = Material(name=name, **props)
            except InputError as err:
                raise InputError(f"{where}: materials.{name}: {err}") from None
        if not 0.0 < cfg["stock_restitution"] <= 1.0:
            raise InputError(f"{where}: stock_restitution = {cfg['stock_restitution']}: must lie in (0, 1]")
        if not 0.0 < cfg["dt_fraction"] <= 0.05:
            raise InputError(f"{where}: dt_fraction = {cfg['dt_fraction']}: must lie in (0, 0.05] "
                             "(a time step of at most a twentieth of the Hertz contact time)")
        for label, mu in cfg["friction_pairs"].items():
            self.pair(label, where=f"friction_pairs.{label}")
            if not mu >= 0:
                raise InputError(f"{where}: friction_pairs.{label} = {mu}: must be >= 0")
        col = cfg["collisions"]
        for key in ("contact_time_pairs", "restitution_pairs"):
            for i, label in enumerate(col[key]):
                self.pair(label, where=f"collisions.{key}[{i}]")
        self.pair(col["energy_pair"], where="collisions.energy_pair")
        for key in ("speeds", "restitution_speeds", "energy_speeds"):
            for i, v in enumerate(col[key]):
                if not (math.isfinite(v) and v > 0):
                    raise InputError(f"{where}: collisions.{key}[{i}] = {v}: an impact speed must be > 0")
        self._check_beds()

    def _check_beds(self):
        where, beds, imp = self.where, self.cfg["beds"], self.cfg["impacts"]
        for key in ("material", "wall", "incident"):
            self.material(beds[key], where=f"beds.{key}")
        for i, n in enumerate(beds["layers"]):
            if n < 1:
                raise InputError(f"{where}: beds.layers[{i}] = {n}: a bed needs at least one layer")
        for i, law in enumerate(beds["laws"]):
            if law not in LAWS:
                raise InputError(f"{where}: beds.laws[{i}]: unknown contact law {law!r}")
        for key, val in beds["settle"].items():
            if not val > 0:
                raise InputError(f"{where}: beds.settle.{key} = {val}: must be > 0")
        for i, c in enumerate(imp["cases"]):
            if c not in (1, 2, 3):
                raise InputError(f"{where}: impacts.cases[{i}] = {c}: the thesis's impact cases are 1, 2 and 3")
        for i, v in enumerate(imp["speeds"]):
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"{where}: impacts.speeds[{i}] = {v}: an impact speed must be > 0")
        if not 0 < imp["dt_fraction"] <= 0.05:
            raise InputError(f"{where}: impacts.dt_fraction = {imp['dt_fraction']}: must lie in (0, 0.05] "
                             "(a time step of at most a twentieth of the contact time)")
        for key in ("t_free", "t_check"):
            if not imp[key] > 0:
                raise InputError(f"{where}: impacts.{key} = {imp[key]}: must be > 0")
        for name, seq in self.cfg["sequences"].items():
            if not (seq["every"] >= 0 and seq["until"] > 0 and seq["until"] >= seq["every"]):
                raise InputError(f"{where}: sequences.{name}: need 0 <= every <= until and until > 0")
        for n in beds["layers"]:
            for c in imp["cases"]:
                try:
                    self.bed(self.bed_label(n)).impact_point(c, self.materials[beds["incident"]])
                except InputError as err:
                    raise InputError(f"{where}: beds/impacts: {err}") from None
        sb = self.cfg["steel_bed"]
        self.impact(sb["laws"][0] if sb["laws"] else "gaebler", sb["bed"], sb["incident"], 1, sb["v"])
        bare = self.cfg["bottom"]["bare"]
        for v in bare["speeds"]:
            self.collision(self.cfg["laws"][0], "sphere-wall", bare["incident"], bare["wall"], v)
        comp = self.cfg["bottom"]["compliant"]
        for i, name in enumerate(comp["bottoms"]):
            self.material(name, where=f"bottom.compliant.bottoms[{i}]")
            self.impact("gaebler", self.bed_label(comp["layers"], bottom=name), beds["incident"],
                        comp["case"], comp["v"])

    def material(self, name: str, where: str = "") -> Material:
        if not NAME_RE.match(name):
            raise InputError(f"{self.where}: {where or 'material'}: {name!r} is not a valid material name "
                             "(letters, digits and '_' only)")
        try:
            return self.materials[name]
        except KeyError:
            raise InputError(f"{self.where}: {where or 'material'}: unknown material {name!r} "
                             f"(defined: {', '.join(sorted(self.materials)) or 'none'})") from None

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

    def collision(self, law: str, kind: str, a: str, b: str, v: float) -> Collision:
        """The collision a result path names: results/collisions/{law}/{kind}/{a}-{b}/v{v}."""
        where = f"collision {law}/{kind}/{a}-{b}/v{v}"
        if law not in LAWS:
            raise InputError(f"{where}: unknown contact law {law!r} (known: {', '.join(LAWS)})")
        if law not in self.cfg["laws"]:
            raise InputError(f"{where}: law {law!r} is not in the config's laws {self.cfg['laws']}")
        if kind not in KINDS:
            raise InputError(f"{where}: unknown kind {kind!r} (known: {', '.join(KINDS)})")
        pair = self.pair(f"{a}-{b}", wall=(kind == "sphere-wall"), where=where)
        try:
            return Collision(law=law, pair=pair, v=float(v), spin=self.cfg["spin"],
                             dt_fraction=self.cfg["dt_fraction"], restitution=self.cfg["stock_restitution"])
        except InputError as err:
            raise InputError(f"{where}: {err}") from None

    def bed_label(self, layers: int, width: int | None = None, bottom: str | None = None) -> str:
        """'nylon-42x1x9': bed material, particles per odd layer, layers (and '-on-<bottom>')."""
        b = self.cfg["beds"]
        lab = f"{b['material']}-{width or b['width']}x1x{layers}"
        return lab if bottom in (None, b["wall"]) else f"{lab}-on-{bottom}"

    def bed(self, label: str) -> Bed:
        m = BED_LABEL.match(label)
        if not m:
            raise InputError(f"{self.where}: bed {label!r} is not <material>-<width>x1x<layers>")
        mat = self.material(m.group(1), where=f"bed {label}")
        wall = self.material(self.cfg["beds"]["wall"], where="beds.wall")
        bottom = self.material(m.group(5), where=f"bed {label}: bottom") if m.group(5) else None
        if bottom is not None and bottom.d is not None:
            raise InputError(f"{self.where}: bed {label}: bottom {bottom.name!r} is a particle material "
                             "(it has a diameter d); a bottom needs d: null")
        try:
            return Bed(mat, wall, layers=int(m.group(3)), width=int(m.group(2)),
                       stacking="rectangular" if m.group(4) else "orthorhombic", bottom=bottom)
        except InputError as err:
            raise InputError(f"{self.where}: {err}") from None

    def settling(self, law: str, label: str) -> Settling:
        if law not in LAWS:
            raise InputError(f"{self.where}: bed {label}: unknown contact law {law!r} (known: {', '.join(LAWS)})")
        st = self.cfg["beds"]["settle"]
        return Settling(law=law, bed=self.bed(label), incident=self.material(self.cfg["beds"]["incident"]),
                        dt=st["dt"], damping_time=st["damping_time"], t_settle=st["t_settle"], t_check=st["t_check"],
                        spin=self.cfg["spin"], restitution=self.cfg["stock_restitution"])

    def impact(self, law: str, label: str, incident: str, case, v, sequence: str | None = None) -> Impact:
        """The impact a result path names: results/impacts/{law}/{bed}/{incident}/case{case}/v{v}."""
        where = f"impact {law}/{label}/{incident}/case{case}/v{v}"
        imp = self.cfg["impacts"]
        extra = {}
        if sequence is not None:
            if sequence not in self.cfg["sequences"]:
                raise InputError(f"{self.where}: {where}: unknown sequence {sequence!r} "
                                 f"(defined: {', '.join(self.cfg['sequences'])})")
            seq = self.cfg["sequences"][sequence]
            extra = {"t_end": seq["until"], "frame_every": seq["every"], "frame_until": seq["until"],
                     "contacts": bool(seq.get("contacts", False))}
        projectile = self.material(incident, where=where)
        try:
            return Impact(settling=self.settling(law, label), case=int(case), v=float(v), incident=projectile,
                          dt_fraction=imp["dt_fraction"], t_free=imp["t_free"], t_check=imp["t_check"], **extra)
        except (InputError, ValueError) as err:
            raise InputError(f"{self.where}: {where}: {err}") from None


def speed_token(v: float) -> str:
    """Speed as it appears in a path: 1.0 -> '1', 1.5 -> '1.5'."""
    return f"{float(v):g}"


def collision_path(law: str, kind: str, pair_label: str, v: float) -> str:
    """results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json"""
    return f"results/collisions/{law}/{kind}/{pair_label}/v{speed_token(v)}/summary.json"


def bed_path(law: str, label: str) -> str:
    """results/beds/{law}/{bed}/summary.json (beside bed.restart)"""
    return f"results/beds/{law}/{label}/summary.json"


def impact_path(law: str, label: str, incident: str, case: int, v: float) -> str:
    """results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/summary.json"""
    return f"results/impacts/{law}/{label}/{incident}/case{case}/v{speed_token(v)}/summary.json"


def sequence_path(law: str, label: str, incident: str, case: int, v: float, seq: str) -> str:
    """results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json (beside dump.frames)"""
    return f"results/sequences/{law}/{label}/{incident}/case{case}/v{speed_token(v)}/{seq}/summary.json"
