"""The contact laws side by side: stock laws against the restitution they are given, the thesis
law's speed dependence, the chapter-2 models in the elastic limit, thornton_ning against Thornton (1997) and Thornton &
Ning (1998)."""

import copy
import dataclasses
import math
from pathlib import Path

import pytest
from helpers import run

from liggghts_inputs.config import Settings, validate
from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.runs.collision import Collision
from postprocess import twobody


@pytest.mark.parametrize("law", ["hertz", "hooke"])
@pytest.mark.parametrize("e", [0.5, 0.85])
def test_stock_laws_return_the_restitution_they_are_given(settings, engine, tmp_path, law, e):
    """Stock hertz and hooke are built to a coefficient of restitution: steel-nylon at 0.5, 4.5 and
    10 m/s bounces with it to 1 %."""
    for v in (0.5, 4.5, 10):
        s = run(Collision(law, settings.pair("steel-nylon"), v, restitution=e), tmp_path / f"{v}")
        assert s["restitution"] == pytest.approx(e, rel=1e-2)


def test_thesis_law_restitution_falls_above_yield(settings, engine, tmp_path):
    """Above the limiting elastic velocity (eq 4.20: 0.30 m/s for steel-nylon) the loop area grows
    faster than the kinetic energy: e(1) > e(4.5) > e(8) and all below 1; below it e = 1 (1e-3)."""
    p = settings.pair("steel-nylon")
    assert theory.limiting_elastic_velocity(p) < 0.5
    e = [run(Collision("gaebler", p, v), tmp_path / f"{v}")["restitution"] for v in (0.2, 1, 4.5, 8)]
    assert e[0] == pytest.approx(1.0, abs=1e-3)
    assert 1 > e[1] > e[2] > e[3] > 0


def test_two_body_model_and_dem_agree_in_the_elastic_limit(settings, engine, tmp_path):
    """Without adhesion (gamma = 0) and below yield both give e = 1 (DEM to 1e-5)."""
    dry = dataclasses.replace(settings.materials["nylon"], gamma=0.0)
    p = Pair(dry, dry)
    v = 0.5 * theory.limiting_elastic_velocity(p)
    s = run(Collision("gaebler", p, v), tmp_path / "dry")
    assert s["restitution"] == pytest.approx(1.0, abs=1e-5)
    assert twobody.collide(p, v).e == 1.0


def test_thornton_ning_does_not_depend_on_which_body_is_i(settings, engine, tmp_path):
    """thornton_ning's yield is the pair's (custom_contact/patches/0005: p_y = 1.59 min sigma_y at
    R*, as the thesis law's); LIGGGHTS 3.8's own took the yield radius from particle i's type alone,
    so that steel hitting nylon gave e = 0.755 at 1 m/s and nylon hitting steel 0.998. Now the same
    relative motion gives the same restitution either way (1e-9) and it yields (e < 0.95)."""
    sn = run(Collision("thornton_ning", settings.pair("steel-nylon"), 1.0, restitution=0.9), tmp_path / "sn")
    ns = run(Collision("thornton_ning", settings.pair("nylon-steel"), 1.0, restitution=0.9), tmp_path / "ns")
    assert sn["restitution"] == pytest.approx(ns["restitution"], rel=1e-9)
    assert 0 < sn["restitution"] < 0.95


@pytest.mark.parametrize("v", [1.0, 4.5, 8.0])
def test_thornton_ning_without_adhesion_is_thorntons_1997_law(settings, engine, tmp_path, v):
    """With Gamma = 0 thornton_ning is Thornton's (1997) elastic-perfectly plastic law (Hertz, the
    linear plastic branch, Hertzian unloading on the radius R_p), whose restitution has a closed
    form (theory.thornton_1997_restitution); steel on nylon at 1, 4.5 and 8 m/s, to 2e-3 (the
    time step: a five-hundredth of the Hertz contact time). LIGGGHTS 3.8's own gave 0.662, 0.450,
    0.389 against Thornton's 0.847, 0.600, 0.521."""
    dry = {k: dataclasses.replace(settings.materials[k], gamma=0.0) for k in ("steel", "nylon")}
    p = Pair(dry["steel"], dry["nylon"])
    s = run(Collision("thornton_ning", p, v, restitution=0.9), tmp_path / "dry")
    assert s["restitution"] == pytest.approx(theory.thornton_1997_restitution(p, v), abs=2e-3)


def _elastic_adhesive_pair(settings):
    """Two 29 um bronze spheres that cannot yield (sigma_y 1000 times bronze's): JKR contacts."""
    b = settings.materials["bronze"]
    hard = dataclasses.replace(b, sigma_y=1000.0 * b.sigma_y)
    return Pair(hard, hard)


@pytest.mark.parametrize("ratio", [0.8, 1.5, 3.0])
def test_thornton_ning_sticks_below_the_jkr_sticking_velocity(settings, engine, tmp_path, ratio):
    """Elastic adhesive spheres (Thornton & Ning 1998): the only loss of a collision is the work
    W that separates the JKR contact at its pull-off, so they stick below v_s = sqrt(2 W / m*)
    (theory.sticking_velocity_jkr) and above it rebound with e = sqrt(1 - (v_s / v)^2). Two
    29 um bronze spheres that cannot yield at 0.8, 1.5 and 3 v_s: stuck (no rebound), then e to
    0.01 (at a hundredth of the Hertz contact time a step; 1e-4 at a five-hundredth). (LIGGGHTS
    3.8's own cannot run them: its yield radius ratio a_y / r_i must lie below 1, and for these
    spheres it is about 5.)"""
    p = _elastic_adhesive_pair(settings)
    v_s = theory.sticking_velocity_jkr(p)
    v = ratio * v_s
    assert v < 0.5 * theory.limiting_elastic_velocity(p)  # no yield
    tau = theory.hertz_contact_time(p, v)
    s = run(Collision("thornton_ning", p, v, restitution=0.9, dt_fraction=0.01, tend=60 * tau), tmp_path / "c")
    if ratio < 1:
        assert not s["restitution"], s["restitution"]
    else:
        assert s["restitution"] == pytest.approx(math.sqrt(1.0 - 1.0 / ratio**2), abs=0.01)


@pytest.mark.parametrize("v", [0.05, 0.5])
def test_thornton_ning_yielding_adhesive_collision_follows_its_force_law(settings, engine, tmp_path, v):
    """Two 29 um bronze spheres at 0.05 and 0.5 m/s, far above their limiting elastic velocity
    (7.6 mm/s): JKR loading, the plastic branch, unloading on the curve of R_p through the neck.
    The engine's restitution equals the same force law integrated as an ODE
    (theory.thornton_ning_restitution) to 2e-3 (measured: 4e-4 at this step, a hundredth of the Hertz
    contact time; 6e-5 at a five-hundredth)."""
    p = Pair(settings.materials["bronze"], settings.materials["bronze"])
    assert v > 5 * theory.limiting_elastic_velocity(p)
    tau = theory.hertz_contact_time(p, v)
    s = run(Collision("thornton_ning", p, v, restitution=0.9, dt_fraction=0.01, tend=20 * tau), tmp_path / "c")
    assert s["restitution"] == pytest.approx(theory.thornton_ning_restitution(p, v), abs=2e-3)


@pytest.mark.parametrize("pair", ["steel_100Cr6-steel_100Cr6", "steel-nylon", "nylon-nylon", "steel-perspex"])
def test_thornton_ning_collisions_of_the_law_comparison_finish(settings, engine, tmp_path, pair):
    """Every thornton_ning collision of the law comparison finishes with a finite restitution in
    (0, 1], 1 below yield to 1e-6 (the stock law ended every steel-steel collision in NaN: an unloading step past the
    pull-off force was stored and the next took the square root of a negative number)."""
    p = settings.pair(pair, wall=pair.endswith("perspex"))
    for v in (1.0, 4.5, 8.0):
        s = run(Collision("thornton_ning", p, v, restitution=0.9), tmp_path / f"{v}")
        assert s["restitution"] is not None and 0 < s["restitution"] <= 1 + 1e-6, (v, s["restitution"])


def test_calibrated_restitution_comes_from_the_thesis_law_run(settings, engine, tmp_path, monkeypatch):
    """With stock_restitution: calibrated a stock law's pair gets the thesis law's restitution at the
    reference speed, as the deck itself printed it into that collision's run record (a simulation
    output: no analysis job stands between the two runs); the analysis of the same dump measures
    the same restitution (to 1e-12); a missing calibration is an error."""
    cal = settings.collision("gaebler", "sphere-sphere", "nylon", "steel", settings.cfg["restitution_reference_speed"])
    monkeypatch.chdir(tmp_path)  # calibrations resolve against ./results: nothing there yet
    with pytest.raises(InputError, match="has not been run"):
        settings.collision("hertz", "sphere-sphere", "steel", "nylon", 2.0)
    s = run(cal, tmp_path / Path(settings.calibration_path(cal.pair.a, cal.pair.b)).parent.parent)
    col = settings.collision("hertz", "sphere-sphere", "steel", "nylon", 2.0)
    assert col.restitution[0][1] == col.restitution[1][0] == s["run"]["engine_restitution"]
    assert s["run"]["engine_restitution"] == pytest.approx(s["restitution"], rel=1e-12)
    assert 0 < s["restitution"] < 1


@pytest.mark.parametrize(
    "change,message",
    [
        ({"stock_restitution": 1.5}, "stock_restitution = 1.5: must lie in \\(0, 1\\]"),
        ({"stock_restitution": 0.0}, "stock_restitution = 0.0: must lie in \\(0, 1\\]"),
        ({"stock_restitution": {"steel-nylon": 1.2}}, "stock_restitution.steel-nylon = 1.2"),
        ({"laws": ["gaebler", "dmt"]}, "laws.1: 'dmt' is not one of"),
    ],
)
def test_bad_law_settings_are_rejected(settings, change, message):
    cfg = copy.deepcopy(settings.cfg)
    cfg.update(change)
    with pytest.raises(InputError, match=message):
        validate(cfg)


def test_stock_law_without_a_restitution_is_rejected(settings):
    cfg = copy.deepcopy(settings.cfg)
    cfg["stock_restitution"] = {"nylon-nylon": 0.8}
    s = Settings(cfg)
    with pytest.raises(InputError, match="needs a restitution for the pair steel-nylon"):
        s.collision("hooke", "sphere-sphere", "steel", "nylon", 2.0)
    with pytest.raises(InputError, match="unknown contact law 'jkr'"):
        s.collision("jkr", "sphere-sphere", "steel", "nylon", 2.0)


@pytest.mark.parametrize("pair_label", ["steel-nylon", "nylon-nylon"])
def test_thesis_law_restitution_matches_an_independent_integration(settings, engine, tmp_path, pair_label):
    """The engine's e(v) and contact time against SciPy's adaptive integration of the same law
    (eqs 4.9-4.17 as an ODE, theory.restitution_by_integration), below and above yield:
    restitution to 1e-5 absolute, contact time and delta_max to 1e-5 relative (measured: 2e-6;
    velocity Verlet at 0.002 contact times per step, contact ends interpolated linearly)."""
    p = settings.pair(pair_label)
    for v in (0.2, 1.0, 4.5, 10.0):
        s = run(settings.collision("gaebler", "sphere-sphere", *pair_label.split("-"), v), tmp_path / f"{v}")
        ref = theory.restitution_by_integration(p, v)
        assert s["restitution"] == pytest.approx(ref["restitution"], abs=1e-5), v
        assert s["contact_time_s"] == pytest.approx(ref["contact_time_s"], rel=1e-5), v
        assert s["max_overlap_m"] == pytest.approx(ref["max_overlap_m"], rel=1e-5), v


@pytest.mark.parametrize("e", [0.6, 1.0])
def test_hooke_contact_time_is_its_closed_form(settings, engine, tmp_path, e):
    """Stock hooke is a linear spring-dashpot: its overlap returns to zero after exactly
    pi / w_d = sqrt(m*/k_n) sqrt(pi^2 + ln^2 e) (theory.hooke_contact_time), at every impact speed,
    with k_n the Hertz secant stiffness at the configured characteristic velocity; to 1e-3 (measured:
    3e-6 undamped, 6e-4 damped: LIGGGHTS's dashpot sees the half-step velocity, a first-order error)."""
    p = settings.pair("steel-nylon")
    V = settings.cfg["hooke_characteristic_velocity"]
    t_c = theory.hooke_contact_time(p, V, e)
    for v in (1.0, 8.0):
        s = run(Collision("hooke", p, v, restitution=e, characteristic_velocity=V), tmp_path / f"{v}")
        assert s["contact_time_s"] == pytest.approx(t_c, rel=1e-3), v
        assert s["restitution"] == pytest.approx(e, rel=1e-3), v


@pytest.mark.parametrize("ratio", [0.8, 0.885])
def test_a_pair_still_held_at_the_end_is_stuck(settings, engine, tmp_path, ratio):
    """Two elastic adhesive spheres under thornton_ning just below their sticking velocity, run for the
    single contact's time (liggghts_inputs.single_contact.collision): at the end the JKR contact still
    holds them (its normal force not zero: a tension past zero overlap at 0.8 v_s, a compression as the
    held pair swings back at 0.885 v_s). The summary says so: stuck, not separated, no restitution, no
    contact end or contact time (by the overlap's sign alone the summary said separated, with e = 0.72
    and 0.95)."""
    from liggghts_inputs.runs import single_contact

    p = _elastic_adhesive_pair(settings)
    s = run(single_contact.collision("thornton_ning", p, ratio * theory.sticking_velocity_jkr(p)), tmp_path / "c")
    assert s["normal_force_end_N"] != 0  # held by the contact
    assert s["stuck"] and not s["separated"]
    assert s["restitution"] is None and s["contact_end_s"] is None and s["contact_time_s"] is None


def test_each_law_reports_yield_by_its_own_criterion(settings, engine, tmp_path):
    """thornton_ning yields where the JKR contact's mean pressure reaches p_y = 1.59 sigma_y
    (theory.thornton_ning_yield_overlap). Two 29 um bronze spheres at 0.5 m/s go past it: yielded, that
    overlap reported as their elastic limit, and as their permanent overlap the offset of the JKR curve
    they unload on (theory.thornton_ning_unloading_offset, > 0, to 1e-9 of the largest overlap at the
    measured one); the elastic adhesive pair at 3 v_s stays below it and keeps none (0). hertz cannot
    yield: yielded, its elastic limit and both plastic overlaps are null. (The summaries said
    yielded: false for every law but the thesis law, gave the thesis law's elastic limit whatever law
    ran, and fitted a plastic overlap of about 2e-10 m to contacts that never yielded.)"""
    bronze = Pair(settings.materials["bronze"], settings.materials["bronze"])
    tau = theory.hertz_contact_time(bronze, 0.5)
    s = run(Collision("thornton_ning", bronze, 0.5, restitution=0.9, dt_fraction=0.01, tend=20 * tau), tmp_path / "y")
    d_y = theory.thornton_ning_yield_overlap(bronze)
    assert s["yielded"] is True and s["max_overlap_m"] > d_y
    assert s["elastic_limit_overlap_m"] == pytest.approx(d_y, rel=1e-12)
    offset = theory.thornton_ning_unloading_offset(bronze, s["max_overlap_m"])
    assert s["plastic_overlap_theory_m"] == pytest.approx(offset, abs=1e-9 * s["max_overlap_m"]) and offset > 0
    assert s["plastic_overlap_m"] is None

    hard = _elastic_adhesive_pair(settings)
    v = 3 * theory.sticking_velocity_jkr(hard)
    tau = theory.hertz_contact_time(hard, v)
    s = run(Collision("thornton_ning", hard, v, restitution=0.9, dt_fraction=0.01, tend=60 * tau), tmp_path / "e")
    assert s["yielded"] is False and s["max_overlap_m"] < theory.thornton_ning_yield_overlap(hard)
    assert s["plastic_overlap_theory_m"] == 0.0 and s["plastic_overlap_m"] is None

    s = run(Collision("hertz", settings.pair("steel-nylon"), 1.0, restitution=0.9), tmp_path / "h")
    assert s["separated"] and not s["stuck"] and s["restitution"] > 0
    for key in ("yielded", "elastic_limit_overlap_m", "plastic_overlap_m", "plastic_overlap_theory_m"):
        assert s[key] is None, key
