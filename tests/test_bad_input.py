"""Bad input gets a clear error that says what and where, before any run, and writes nothing."""

import copy
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import shipped_config

from liggghts_inputs.config import validate
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.collision import Collision

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def cfg():
    return shipped_config()


def _bad(cfg, path, value):
    c = copy.deepcopy(cfg)
    node = c
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return c


@pytest.mark.parametrize(
    "path,value,message",
    [
        (("materials", "nylon", "nu"), 0.5, "materials.nylon: .*Poisson ratio must lie in \\(-1, 0.5\\)"),
        (("materials", "nylon", "nu"), 0.7, "materials.nylon: .*Poisson ratio"),
        (("materials", "steel", "E"), 0.0, "materials.steel: .*Young's modulus must be > 0"),
        (("materials", "steel", "E"), -1e9, "materials.steel: .*Young's modulus must be > 0"),
        (("materials", "steel", "sigma_y"), 0.0, "materials.steel: .*yield stress must be > 0"),
        (("materials", "steel", "d"), -1e-3, "materials.steel: .*diameter must be > 0"),
        (("dt_fraction",), 0.06, "dt_fraction = 0.06: .*twentieth of the Hertz contact time"),
        (("collisions", "speeds"), [1.0, 0.0], "collisions.speeds\\[1\\] = 0.0: an impact speed must be > 0"),
        (("collisions", "speeds"), [-2.0], "collisions.speeds\\[0\\] = -2.0"),
        (("collisions", "energy_pair"), "steel-unobtainium", "unknown material 'unobtainium'"),
        (("laws",), ["gaebler", "jkr"], "laws.1: 'jkr' is not one of"),
        (("stock_restitution",), 1.5, "stock_restitution = 1.5: must lie in \\(0, 1\\]"),
        (("hooke_characteristic_velocity",), 0.0, "hooke_characteristic_velocity"),
        (("studies", "friction", "case"), 4, "studies.friction.case"),
        (("beds", "settle", "until_rest"), -1e-6, "beds.settle.until_rest = -1e-06: must be >= 0"),
        (("beds", "settle", "until_rest"), 1e-4, "beds.settle.until_rest = 0.0001: .*below the settled bed's rest"),
        (("materials", "nylon", "mu_r"), -0.1, "materials.nylon: .*rolling friction coefficient must be >= 0"),
        # rolling resistance where it cannot act: the pipeline's collisions and beds have no spin
        (("materials", "nylon", "mu_r"), 0.1, "rolling friction \\(mu_r > 0 of nylon\\)"),
    ],
)
def test_bad_config_is_rejected_with_its_location(cfg, path, value, message):
    with pytest.raises(InputError, match=message):
        validate(_bad(cfg, path, value))


@pytest.mark.parametrize("name", ["nylon;rm -rf", "a b", "$(id)", "x|y", "steel`", "../up", "-x"])
def test_material_names_with_shell_metacharacters_are_rejected(cfg, name):
    c = copy.deepcopy(cfg)
    c["materials"][name] = dict(c["materials"]["nylon"])
    with pytest.raises(InputError, match="materials"):
        validate(c)


def test_unknown_law_and_material_in_a_target(settings):
    with pytest.raises(InputError, match="unknown contact law 'jkr'"):
        settings.collision("jkr", "sphere-sphere", "steel", "nylon", 1)
    with pytest.raises(InputError, match="unknown material 'copper'"):
        settings.collision("gaebler", "sphere-sphere", "steel", "copper", 1)
    with pytest.raises(InputError, match=r"impact speed 0 m/s: must lie in \(0, 50\] m/s \(config max_speed = 50\)"):
        settings.collision("gaebler", "sphere-sphere", "steel", "nylon", 0)
    with pytest.raises(InputError, match="no diameter d: it can only be a wall"):
        settings.collision("gaebler", "sphere-sphere", "steel", "perspex", 1)


def test_time_step_larger_than_a_twentieth_of_the_contact_time(settings):
    pair = settings.pair("steel-nylon")
    with pytest.raises(InputError, match="twentieth"):
        Collision("gaebler", pair, 1.0, dt_fraction=0.051)
    with pytest.raises(InputError, match="restitution"):
        Collision("hertz", pair, 1.0, restitution=0.0)


def _snakemake(tmp_path, cfg, *targets):
    cfgfile = tmp_path / "config.yaml"
    cfgfile.write_text(yaml.safe_dump(cfg))
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        *targets,
        "-c1",
        "-n",
        "--snakefile",
        str(ROOT / "Snakefile"),
        "--directory",
        str(tmp_path / "work"),
        "--configfile",
        str(cfgfile),
    ]
    return subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})


@pytest.mark.workflow
def test_snakemake_refuses_bad_config_before_any_run(tmp_path, cfg):
    proc = _snakemake(tmp_path, _bad(cfg, ("materials", "nylon", "nu"), 0.55))
    assert proc.returncode != 0
    assert "materials.nylon" in proc.stderr + proc.stdout and "Poisson ratio" in proc.stderr + proc.stdout
    assert not (tmp_path / "work" / "results").exists()


@pytest.mark.workflow
def test_snakemake_refuses_a_target_with_an_unknown_material(tmp_path, cfg):
    proc = _snakemake(tmp_path, cfg, "results/collisions/gaebler/sphere-sphere/steel-copper/v1/summary.json")
    out = proc.stderr + proc.stdout
    assert proc.returncode != 0 and "unknown material 'copper'" in out
    assert not (tmp_path / "work" / "results").exists()


def test_shipped_default_materials_includes_match_the_config(settings):
    """liggghts_inputs/materials/*.in (the decks' defaults for running by hand, stock restitution 1)
    are what the workflow writes from config/config.yaml for those materials."""
    from liggghts_inputs.engine.includes import materials_include
    from liggghts_inputs.engine.launch import DECKS

    for name, names in (
        ("steel-nylon-perspex", ("steel", "nylon", "perspex")),
        ("nylon-steel-perspex-perspex", ("nylon", "steel", "perspex", "perspex")),
    ):
        types = [settings.materials[n] for n in names]
        mu = [[min(a.mu, b.mu) for b in types] for a in types]
        assert (DECKS / "materials" / f"{name}.in").read_text() == materials_include(types, mu, 1.0)


@pytest.mark.workflow
@pytest.mark.workflow
@pytest.mark.parametrize(
    "beds,message",
    [
        ({"nylon-7x1x3": 8}, "mpi.beds.nylon-7x1x3: bed nylon-7x1x3: 8 MPI ranks: a planar bed 7 particles wide"),
        ({"nylon-7x1x3": 0}, "['mpi']['beds']['nylon-7x1x3']"),  # the schema, checked by Snakemake itself
    ],
)
def test_impossible_rank_counts_are_rejected_before_any_run(tmp_path, cfg, beds, message):
    """Zero ranks, or more ranks than a planar bed has columns to give each sub-domain, stop the
    workflow with the key that says so; nothing is written."""
    c = copy.deepcopy(cfg)
    c["mpi"]["beds"] = beds
    proc = _snakemake(tmp_path, c, "results/impacts/gaebler/nylon-7x1x3/steel/case1/v3/summary.json")
    out = proc.stderr + proc.stdout
    assert proc.returncode != 0 and message in out
    assert not (tmp_path / "work" / "results").exists()


@pytest.mark.workflow
@pytest.mark.parametrize(
    "target,message",
    [
        (
            "results/impacts/gaebler/nylon-42x1x9/steel/case1/v100000/summary.json",
            "impact speed 100000 m/s: must lie in (0, 50] m/s (config max_speed = 50)",
        ),
        (
            "results/impacts/gaebler/nylon-42x1x9/steel/case1/v-1/summary.json",
            "impact speed -1 m/s: must lie in (0, 50] m/s",
        ),
        (
            "results/collisions/gaebler/sphere-sphere/steel-nylon/v0/summary.json",
            "collision gaebler/sphere-sphere/steel-nylon/v0: impact speed 0 m/s",
        ),
        ("results/fouling/main/impacts/w12/b2/v60/k1/summary.json", "impact b2/v60/k1: impact speed 60 m/s"),
    ],
)
def test_a_target_speed_outside_the_configured_bound_is_refused(tmp_path, cfg, target, message):
    """A speed in a target path outside (0, max_speed] stops Snakemake before any run with the bound
    and the target it came from (not a run planned at 100 km/s, not a generic 'No rule')."""
    proc = _snakemake(tmp_path, cfg, target)
    out = proc.stderr + proc.stdout
    assert proc.returncode != 0 and message in out, out[-3000:]
    assert not (tmp_path / "work" / "results").exists()


@pytest.mark.workflow
def test_a_target_number_that_is_not_a_number_says_what_a_valid_name_is(tmp_path, cfg):
    """Every number a target names (v, theta, case, spin, step) written as something else, as a
    float's other spellings or as a name (vabc, vnan, v1e-30, ...), stops Snakemake before any run
    with what is wrong and what a valid name looks like, not a generic 'No rule to produce' (a dry
    run a target: the first error stops a run)."""
    speed, angle, case = "an impact speed", "an incidence angle", "an impact case"
    targets = [
        ("results/collisions/hertz/sphere-sphere/steel-nylon/vabc/summary.json", f"vabc does not name {speed}"),
        ("results/fouling/main/impacts/w12/b2/v1e-30/k1/summary.json", f"v1e-30 does not name {speed}"),
        ("results/oblique/gaebler/sphere-wall/steel-steel/v1/thetanan/summary.json", f"thetanan does not name {angle}"),
        ("results/impacts/gaebler/nylon-42x1x9/steel/casex/v1/summary.json", f"casex does not name {case}"),
        ("results/figures/bed_positions_casea.png", f"casea does not name {case}"),
        ("results/studies/friction/nylon-42x1x5/mu0/spin2/case1/v4.5/summary.json", "spin2 does not name the spin"),
        ("results/fouling/main/edges/stepq.json", "stepq does not name a step of the bisection"),
    ]
    for target, message in targets:
        proc = _snakemake(tmp_path, cfg, target)
        out = proc.stderr + proc.stdout
        assert proc.returncode != 0 and message in out and "as in " in out, (target, out[-3000:])
        assert "No rule to produce" not in out
    assert not (tmp_path / "work" / "results").exists()
