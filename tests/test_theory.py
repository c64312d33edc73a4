"""Closed-form pieces against the reference values of docs/decisions.md (computed from Appendix C)."""

import dataclasses
import math

import pytest

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Material, Pair
from postprocess import twobody


def test_steel_nylon_reference_values(settings):
    p = settings.pair("steel-nylon")
    assert p.Estar == pytest.approx(3.537e9, rel=1e-3)
    assert p.mstar == pytest.approx(6.561e-5, rel=1e-3)
    assert theory.hertz_contact_time(p, 1.0) == pytest.approx(35.1e-6, rel=2e-3)
    assert theory.hertz_contact_time(p, 8.0) == pytest.approx(23.2e-6, rel=2e-3)
    assert theory.limiting_elastic_velocity(p) == pytest.approx(0.3, abs=0.01)


def test_nylon_limiting_elastic_velocity(settings):
    assert theory.limiting_elastic_velocity(settings.pair("nylon-nylon")) == pytest.approx(1.56, abs=0.005)


def test_contact_time_is_2_9432_delta_over_v(settings):
    p = settings.pair("nylon-nylon")
    for v in (0.5, 1.5, 10):
        assert theory.hertz_contact_time(p, v) == pytest.approx(2.9432 * theory.hertz_max_overlap(p, v) / v, rel=1e-12)


def test_unloading_curve_is_continuous_at_the_end_of_the_approach(settings):
    """F_max = (4/3) E* sqrt(R_c) (delta_max - delta_p)^(3/2) (eq 4.15) and R_c = R* at first yield."""
    p = settings.pair("nylon-nylon")
    d_el = theory.elastic_limit_overlap(p)
    _, R_c, d_p = theory.unloading_state(p, d_el * (1 + 1e-12))
    assert R_c == pytest.approx(p.Rstar, rel=1e-9) and d_p == pytest.approx(0.0, abs=1e-9 * d_el)
    for dm in (2 * d_el, 5 * d_el):
        F_max, R_c, d_p = theory.unloading_state(p, dm)
        assert theory.hertz_k(p, R_c) * (dm - d_p) ** 1.5 == pytest.approx(F_max, rel=1e-12)
        assert 0 < d_p < dm and R_c > p.Rstar


def test_two_body_model_is_elastic_below_yield_without_adhesion():
    """e = 1 in the elastic limit when Gamma = 0 (eq 2.5 with Q_p = 0 and no adhesion)."""
    m = Material("dry", E=3.2e9, nu=0.33, sigma_y=86e6, rho=1150, gamma=0.0, mu=0.15, d=5e-3)
    p = Pair(m, m)
    v_el = theory.limiting_elastic_velocity(p)
    r = twobody.collide(p, 0.5 * v_el)
    assert not r.plastic and r.e == 1.0
    assert twobody.collide(p, 3 * v_el).e < 1.0


def test_two_body_elastic_force_is_hertz_without_adhesion():
    """Q_k = Q_e(F) gives F = k delta_max^1.5 with the Hertz delta_max."""
    m = Material("dry", E=3.2e9, nu=0.33, sigma_y=86e6, rho=1150, gamma=0.0, mu=0.15, d=5e-3)
    p = Pair(m, m)
    v = 0.5
    F = twobody.collide(p, v).F_max
    assert F == pytest.approx(theory.hertz_k(p) * theory.hertz_max_overlap(p, v) ** 1.5, rel=1e-9)


def test_rebound_velocities_conserve_momentum(settings):
    p = settings.pair("steel-nylon")
    r = twobody.collide(p, 4.0)
    ma, mb = p.a.mass, p.b.mass
    assert ma * r.v1_rebound + mb * r.v2_rebound == pytest.approx(ma * 4.0, rel=1e-12)
    assert (r.v2_rebound - r.v1_rebound) == pytest.approx(r.e * 4.0, rel=1e-12)
    assert not math.isnan(r.e)


@pytest.mark.parametrize("v", [0.5, 1.0, 4.5, 8.0])
def test_thorntons_1997_closed_form_is_the_thesis_law_without_adhesion(settings, v):
    """Thornton's (1997) closed-form restitution of elastic-perfectly plastic spheres equals the
    thesis law's collision without adhesion integrated as an ODE (its eqs 4.9-4.16 are that model),
    steel on nylon, to 1e-8; it is 1 up to the limiting elastic velocity (eq 4.20)."""
    dry = {k: dataclasses.replace(settings.materials[k], gamma=0.0) for k in ("steel", "nylon")}
    p = Pair(dry["steel"], dry["nylon"])
    e = theory.thornton_1997_restitution(p, v)
    assert e == pytest.approx(theory.restitution_by_integration(p, v)["restitution"], abs=1e-8)
    assert theory.thornton_1997_restitution(p, 0.99 * theory.limiting_elastic_velocity(p)) == 1.0


def test_jkr_sticking_velocity_is_thornton_and_nings(settings):
    """The separation work of an elastic JKR contact (by quadrature of the JKR curve) is Thornton &
    Ning's (1998) 7.09 (Gamma^5 R^4 / E*^2)^(1/3), and the sticking velocity of a 29 um bronze sphere
    on a bronze wall their v_s = 1.84 (Gamma^5 / (rho^3 E*^2 R^5))^(1/6), both to their constants'
    rounding (1e-3)."""
    b = settings.materials["bronze"]
    p = settings.pair("bronze-bronze_plate", wall=True)
    G, E, R = p.Gamma, p.Estar, p.Rstar
    assert theory.jkr_separation_work(p) == pytest.approx(7.09 * (G**5 * R**4 / E**2) ** (1 / 3), rel=1e-3)
    v_s = 1.84 * (G**5 / (b.rho**3 * E**2 * R**5)) ** (1 / 6)
    assert theory.sticking_velocity_jkr(p) == pytest.approx(v_s, rel=1e-3)


def test_thornton_ning_ode_reduces_to_its_references(settings):
    """The thornton_ning force law integrated as an ODE (theory.thornton_ning_restitution, independent
    of the engine) gives Thornton's (1997) closed form without adhesion (steel on nylon, 1e-8) and,
    for elastic adhesive spheres, the JKR energy balance e = sqrt(1 - (v_s / v)^2) (1e-8), sticking
    below v_s."""
    dry = {k: dataclasses.replace(settings.materials[k], gamma=0.0) for k in ("steel", "nylon")}
    p = Pair(dry["steel"], dry["nylon"])
    for v in (1.0, 4.5):
        assert theory.thornton_ning_restitution(p, v) == pytest.approx(theory.thornton_1997_restitution(p, v), abs=1e-8)
    b = settings.materials["bronze"]
    hard = dataclasses.replace(b, sigma_y=1000.0 * b.sigma_y)
    q = Pair(hard, hard)
    v_s = theory.sticking_velocity_jkr(q)
    assert theory.thornton_ning_restitution(q, 0.8 * v_s) == 0.0
    assert theory.thornton_ning_restitution(q, 2.0 * v_s) == pytest.approx(math.sqrt(0.75), abs=1e-8)
