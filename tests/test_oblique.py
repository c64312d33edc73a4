"""Friction proven on oblique impacts: the thesis law's collisions against rigid-body impact theory.

Theory (postprocess/oblique.py, Maw, Barber & Fawcett 1976 in the rigid limit; Thornton 1997): with
the normal impulse J_n = m* (1 + e_n) v_n, Coulomb friction gives J_t = mu J_n while the contact
slides. It slides throughout for tan(theta) > k mu (1 + e_n) (k = 1 without spin, 7/2 with it), and
then e_t = 1 - mu (1 + e_n) / tan(theta); otherwise the contact point stops: e_t = 0 without spin,
and with spin it rolls, e_t = 5/7, the spin after omega = (5/2) J_t / (m R).
"""

import dataclasses

import pytest

from liggghts_inputs.runs.collision import simulate
from postprocess.oblique import rigid_body, summarise

ANGLES = (5, 15, 30, 45, 60, 80)
CASES = [("sphere-wall", "steel", "perspex"), ("sphere-sphere", "nylon", "nylon")]


def _run(settings, tmp_path, kind, a, b, theta, spin, tangential="kinetic_coulomb", v=2.0):
    col = dataclasses.replace(settings.oblique("gaebler", kind, a, b, v, theta), spin=spin, tangential=tangential)
    dest = tmp_path / f"{kind}-{int(spin)}-{tangential}-{theta}"
    simulate(col, dest / "run")
    return summarise(col, theta, dest / "run")


def test_rigid_body_theory_limits():
    """The theory itself: gross sliding at grazing incidence leaves e_t -> 1; below the transition
    e_t is 0 (spin off) or 5/7 (rolling); at the transition both branches meet."""
    assert rigid_body(0.8, 0.2, 89.9, False)["e_t"] == pytest.approx(1.0, abs=1e-3)
    assert rigid_body(0.8, 0.2, 5.0, False)["e_t"] == 0.0
    assert rigid_body(0.8, 0.2, 5.0, True)["e_t"] == pytest.approx(5.0 / 7.0)
    import math

    th = math.degrees(math.atan(3.5 * 0.2 * 1.8))
    assert rigid_body(0.8, 0.2, th + 1e-6, True)["e_t"] == pytest.approx(
        rigid_body(0.8, 0.2, th - 1e-6, True)["e_t"], abs=1e-6
    )


@pytest.mark.parametrize("kind,a,b", CASES)
@pytest.mark.parametrize("spin", [False, True])
def test_kinetic_friction_follows_rigid_body_theory(engine, settings, tmp_path, kind, a, b, spin):
    """eq 4.18 (kinetic Coulomb friction, the thesis's) over a sweep of incidence angles: the
    tangential restitution within 0.005 and the rebound angle within 0.3 deg of the theory at the
    measured e_n, the spin after within 1 % on a wall and 6 % between two free spheres (their line
    of centres turns while they slide past each other, which the rigid theory does not have), and
    the gross-sliding/rolling transition where the theory puts it. Fails with the wrong mu, the
    wrong effective tangential mass (2/7 m*) or friction that does not act on the contact point."""
    for theta in ANGLES:
        s = _run(settings, tmp_path, kind, a, b, theta, spin)
        t = s["theory"]
        where = f"{kind} {a}-{b} theta {theta} spin {spin}"
        assert s["tangential_restitution"] == pytest.approx(t["e_t"], abs=0.005), where
        assert s["rebound_angle_deg"] == pytest.approx(t["rebound_angle_deg"], abs=0.3), where
        if spin:
            rel = 0.01 if kind == "sphere-wall" else 0.06
            assert s["spin_after_radps"] == pytest.approx(t["spin_after_radps"], rel=rel), where
        else:
            assert s["spin_after_radps"] == 0.0, where


@pytest.mark.parametrize("kind,a,b", CASES)
def test_sticking_friction_slides_like_kinetic_and_reverses_where_it_sticks(engine, settings, tmp_path, kind, a, b):
    """LIGGGHTS's history model with the law's tangential spring (8 G* a): in gross sliding (theta
    60 and 80 deg) it gives the same impulse as kinetic friction (e_t within 0.005 of the theory);
    where the contact sticks (theta 5 deg, spin off) the spring gives its energy back and the
    tangential velocity reverses (e_t < -0.5; Maw, Barber & Fawcett's tangential rebound), which a
    kinetic friction cannot do (e_t = 0)."""
    for theta in (60, 80):
        s = _run(settings, tmp_path, kind, a, b, theta, False, "history")
        assert s["tangential_restitution"] == pytest.approx(s["theory"]["e_t"], abs=0.005)
    stick = _run(settings, tmp_path, kind, a, b, 5, False, "history")
    assert stick["tangential_restitution"] < -0.5
    kinetic = _run(settings, tmp_path, kind, a, b, 5, False, "kinetic_coulomb")
    assert kinetic["tangential_restitution"] == pytest.approx(0.0, abs=1e-6)
