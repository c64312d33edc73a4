"""Single collisions run by the real engine against the theory they must obey.

Each test states the theory it checks and its tolerance; a wrong law fails it.
"""

import dataclasses
import json
import math

import numpy as np
import pytest
from helpers import dump, run

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair
from liggghts_inputs.runs.collision import Collision
from postprocess.collision import analyse
from postprocess.dump import read_dump


def _run(col, tmp_path, name):
    return run(col, tmp_path / name)


def test_elastic_nylon_collision_is_hertz(settings, engine, tmp_path):
    """Nylon-nylon at 1.5 m/s (below v_el = 1.56 m/s, eq 4.20) is a Hertz impact:
    contact time 2.9432 delta_max / v and delta_max = (15 m* v^2 / (16 E* sqrt R*))^(2/5)
    within 0.5 %; the energy ledger closes to 1e-4 of the kinetic energy, e = 1 to 1e-4."""
    col = settings.collision("gaebler", "sphere-sphere", "nylon", "nylon", 1.5)
    s = _run(col, tmp_path, "elastic")
    p, v = col.pair, 1.5
    d_h = theory.hertz_max_overlap(p, v)
    assert s["max_overlap_m"] == pytest.approx(d_h, rel=5e-3)
    assert s["contact_time_s"] == pytest.approx(2.9432 * d_h / v, rel=5e-3)
    assert abs(s["energy"]["closure_rel"]) <= 1e-4
    assert s["restitution"] == pytest.approx(1.0, abs=1e-4)
    assert not s["yielded"] and s["plastic_overlap_m"] < 1e-3 * d_h


@pytest.fixture(scope="module")
def plastic(settings, engine, tmp_path_factory):
    """Nylon-nylon at 10 m/s (elastic-plastic), run once for the tests below."""
    col = settings.collision("gaebler", "sphere-sphere", "nylon", "nylon", 10)
    out = tmp_path_factory.mktemp("plastic") / "run"
    return col, run(col, out), out


def test_elastic_plastic_nylon_collision(engine, plastic):
    """At 10 m/s the pair yields: delta_p > 0 equal to the eq 4.15-4.16 value for the reached
    delta_max (0.1 %), e < 1, and the ledger (plastic loop area + adhesion) closes to 1e-4."""
    col, s, _ = plastic
    assert s["yielded"] and s["plastic_overlap_m"] > 0
    _, _, d_p = theory.unloading_state(col.pair, s["max_overlap_m"])
    assert s["plastic_overlap_m"] == pytest.approx(d_p, rel=1e-3)
    assert s["restitution"] < 1
    assert abs(s["energy"]["closure_rel"]) <= 1e-4
    assert s["energy"]["plastic_J"] > 0.1 * s["energy"]["kinetic_in_J"]


def test_plastic_loading_branch_is_linear(engine, plastic):
    """Above delta_el the loading force is F_el + pi y R* (delta - delta_el) (eq 4.13), 0.1 %."""
    col, _, out = plastic
    _, series = analyse(read_dump(dump(out, "dump.collision")), col)
    d, F = series["overlap_m"], series["normal_force_N"]
    i_max = int(np.argmax(d))
    p = col.pair
    load = (np.arange(len(d)) <= i_max) & (d > 1.5 * theory.elastic_limit_overlap(p))
    expected = theory.loading_force(p, d[load])
    # the engine's net force is F_cn - F_adh(R_c(delta)): add the adhesion back and compare F_cn
    rc = np.array([theory.unloading_state(p, x)[1] for x in d[load]])
    F_cn = F[load] + 1.5 * math.pi * rc * p.Gamma
    assert np.allclose(F_cn, expected, rtol=1e-3)


def test_swapping_i_and_j_gives_the_same_forces(settings, engine, tmp_path):
    """Steel hitting nylon and nylon hitting steel have the same relative motion, so the
    normal force history must agree (1e-9 relative): the law does not depend on which body is i."""
    a = _run(settings.collision("gaebler", "sphere-sphere", "steel", "nylon", 3), tmp_path, "sn")
    b = _run(settings.collision("gaebler", "sphere-sphere", "nylon", "steel", 3), tmp_path, "ns")
    fa = np.loadtxt(tmp_path / "sn" / "timeseries.csv.gz", delimiter=",", skiprows=1)[:, 2]
    fb = np.loadtxt(tmp_path / "ns" / "timeseries.csv.gz", delimiter=",", skiprows=1)[:, 2]
    assert len(fa) == len(fb)
    assert np.allclose(fa, fb, rtol=1e-9, atol=1e-9 * fa.max())
    for key in ("contact_time_s", "restitution", "max_overlap_m", "plastic_overlap_m"):
        assert a[key] == pytest.approx(b[key], rel=1e-9)


def test_wall_contact_equals_sphere_contact_with_same_effective_body(settings, engine, tmp_path):
    """A sphere (R, m) on a wall has R* = R, m* = m (eqs 2.3, 4.6). Two spheres of radius 2R and
    mass 2m each have the same R*, m*; with materials (sphere, wall) the relative motion and the
    force history must equal the wall contact's (1e-6 relative)."""
    steel, perspex = settings.materials["steel"], settings.materials["perspex"]
    wall = Pair(steel, perspex, wall=True)
    # sphere of diameter 2d and mass 2m: density rho/4
    big = dataclasses.replace(steel, name="steel_big", d=2 * steel.d, rho=steel.rho / 4)
    wall_big = dataclasses.replace(perspex, name="perspex_big", d=2 * steel.d, rho=steel.rho / 4)
    twin = Pair(big, wall_big)
    assert twin.Rstar == pytest.approx(wall.Rstar) and twin.mstar == pytest.approx(wall.mstar)
    sw = _run(Collision("gaebler", wall, 4.0), tmp_path, "wall")
    ss = _run(Collision("gaebler", twin, 4.0), tmp_path, "twin")
    fw = np.loadtxt(tmp_path / "wall" / "timeseries.csv.gz", delimiter=",", skiprows=1)[:, 2]
    fs = np.loadtxt(tmp_path / "twin" / "timeseries.csv.gz", delimiter=",", skiprows=1)[:, 2]
    assert np.allclose(fw, fs, rtol=1e-6, atol=1e-6 * fw.max())
    for key in ("contact_time_s", "restitution", "max_overlap_m", "max_force_N"):
        assert sw[key] == pytest.approx(ss[key], rel=1e-6)


def test_slow_approach_of_small_spheres_sticks(settings, engine, tmp_path):
    """0.5 um nylon spheres meeting at 1 cm/s: adhesion (1.5 pi R* Gamma) pulls them past delta_el,
    the contact yields, R_c grows, and the larger adhesion on the way out holds them: they never
    separate within 100 Hertz contact times."""
    small = dataclasses.replace(settings.materials["nylon"], name="nylon_small", d=0.5e-6)
    col = Collision("gaebler", Pair(small, small), 0.01)
    col = dataclasses.replace(col, tend=100 * col.tau)
    s = _run(col, tmp_path, "stick")
    assert s["yielded"]
    assert not s["separated"] and s["contact_time_s"] is None


def test_pull_off_force_is_one_and_a_half_pi_R_gamma(settings, engine, tmp_path):
    """Two nylon spheres resting in adhesive equilibrium (k delta^1.5 = F_adh) are pulled apart by
    a slowly growing force F: the largest tension the contact carries is F_adh = 1.5 pi R* Gamma
    (eq 4.17; 1e-3), and they part when F reaches it (2 %, dynamic lag of the ramp)."""
    p = settings.pair("nylon-nylon")
    F_adh = theory.adhesion_force(p)
    k = theory.hertz_k(p)
    d_eq = (F_adh / k) ** (2 / 3)
    period = 2 * math.pi / math.sqrt(1.5 * k * math.sqrt(d_eq) / p.mstar)
    rate = 2 * F_adh / (40 * period)
    col = Collision("gaebler", p, 0.0, gap=-d_eq, dt_override=period / 200, tend=30 * period, pull_rate=rate)
    s = _run(col, tmp_path, "pull")
    assert s["max_tension_N"] == pytest.approx(1.5 * math.pi * p.Rstar * p.Gamma, rel=1e-3)
    assert s["separated"]
    assert s["contact_end_s"] * rate == pytest.approx(F_adh, rel=2e-2)


def test_sliding_sphere_decelerates_at_mu_g_and_stops(settings, engine, tmp_path):
    """Spin off: a steel sphere sliding at 5 cm/s on a perspex wall under gravity, resting at its
    normal equilibrium (net normal force m g), decelerates at mu g (eq 4.18; 1e-3) and stops
    without reversing (v_x never below 0, ends below 1e-12 m/s)."""
    p = settings.pair("steel-perspex", wall=True)
    g, m, v0 = 9.81, p.a.mass, 0.05
    k = theory.hertz_k(p)
    d_eq = ((m * g + theory.adhesion_force(p)) / k) ** (2 / 3)
    period = 2 * math.pi / math.sqrt(1.5 * k * math.sqrt(d_eq) / m)
    t_stop = v0 / (p.mu * g)
    col = Collision("gaebler", p, 0.0, vt=v0, gravity=g, gap=-d_eq, dt_override=period / 100, tend=1.3 * t_stop)
    run(col, tmp_path / "slide")
    tr = read_dump(dump(tmp_path / "slide", "dump.collision"))
    vx, t = tr["vx"][:, 0], tr.steps * col.dt
    sliding = vx > 0.2 * v0
    decel = -np.polyfit(t[sliding], vx[sliding], 1)[0]
    assert decel == pytest.approx(p.mu * g, rel=1e-3)
    assert vx.min() >= 0.0
    assert vx[-1] < 1e-12
    assert t[np.argmax(vx < 1e-9)] == pytest.approx(t_stop, rel=1e-2)


def test_same_collision_twice_gives_identical_summaries(settings, engine, tmp_path):
    col = settings.collision("gaebler", "sphere-sphere", "steel", "nylon", 5)
    a = _run(col, tmp_path, "a")
    b = _run(col, tmp_path, "b")
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)


def test_summary_has_provenance_and_ledger(settings, engine, tmp_path):
    # undamped stock Hertz (restitution 1), so that eq 4.4 applies
    s = _run(Collision("hertz", settings.pair("steel-perspex", wall=True), 2.0, restitution=1.0), tmp_path, "h")
    for key in (
        "contact_time_s",
        "restitution",
        "max_overlap_m",
        "max_force_N",
        "plastic_overlap_m",
        "yielded",
        "dt_s",
    ):
        assert key in s
    for key in (
        "kinetic_in_J",
        "kinetic_out_J",
        "elastic_at_max_J",
        "plastic_J",
        "friction_J",
        "adhesion_J",
        "closure_J",
    ):
        assert key in s["energy"]
    prov = s["provenance"]
    assert prov["engine_source_sha256"] == "c18721d9a870c5170f03b91e4f1ffe13335c66ed1f0ff2c64ebd3be91c37867a"
    assert len(prov["law_source_sha256"]) == 64 and len(prov["deck_sha256"]) == 64
    assert s["parameters"]["material_a"]["name"] == "steel"
    # undamped stock Hertz (restitution 1) against eq 4.4 with R* = R, m* = m
    assert s["contact_time_s"] == pytest.approx(
        theory.hertz_contact_time(Pair(settings.materials["steel"], settings.materials["perspex"], wall=True), 2),
        rel=5e-3,
    )


def test_measured_work_integrals_match_the_closed_form_ledger(engine, plastic):
    """The energy ledger's plastic and adhesion terms are closed-form values at the measured
    delta_max; the summary also holds the measured integrals of F_n d(delta) over loading and
    unloading. Their difference, the loop area, must equal plastic + adhesion to 1e-4 of the
    incident kinetic energy, and the loading work must be the kinetic energy of the relative motion,
    m* v^2 / 2, which is all gone at delta_max (1e-3: the sampled integral and the bracketing steps)."""
    col, s, _ = plastic
    e = s["energy"]
    assert e["loop_measured_J"] == pytest.approx(e["loop_closed_form_J"], abs=1e-4 * e["kinetic_in_J"])
    assert e["loop_measured_J"] == pytest.approx(e["normal_work_measured_J"], abs=1e-4 * e["kinetic_in_J"])
    assert e["loading_work_measured_J"] == pytest.approx(0.5 * col.pair.mstar * col.v**2, rel=1e-3)
    assert set(e["definitions"]) >= {"plastic_J", "adhesion_J", "loop_measured_J"}
