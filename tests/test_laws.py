"""The contact laws side by side: stock laws against the restitution they are given, the thesis
law's speed dependence, the chapter-2 models in the elastic limit, thornton_ning's i/j asymmetry."""

import copy
from pathlib import Path
import dataclasses
import pytest

from helpers import run
from liggghts_inputs import theory
from liggghts_inputs.collision import Collision
from liggghts_inputs.config import Settings, validate
from liggghts_inputs.materials import InputError, Pair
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


def test_thornton_ning_depends_on_which_body_is_i(settings, engine, tmp_path):
    """LIGGGHTS 3.8's thornton_ning takes the yield radius from particle i's type only
    (yield_ratio[itype] * r_i), so steel hitting nylon and nylon hitting steel, the same relative
    motion, do not give the same restitution. This records the asymmetry (docs/findings.md reports it); the
    thesis law passes the same test with equality (test_collision.py)."""
    sn = run(Collision("thornton_ning", settings.pair("steel-nylon"), 1.0, restitution=0.9), tmp_path / "sn")
    ns = run(Collision("thornton_ning", settings.pair("nylon-steel"), 1.0, restitution=0.9), tmp_path / "ns")
    assert sn["restitution"] is not None and ns["restitution"] is not None
    assert abs(sn["restitution"] - ns["restitution"]) > 0.05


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
