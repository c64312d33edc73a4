"""The fouling study's single contact (liggghts_inputs/runs/single_contact.py): where one bronze incident
sticks to one bed particle or the plate, from the engine, the law integrated as an ODE and Thornton &
Ning's (1998) closed form."""

import math

import pytest
from conftest import shipped_config

from liggghts_inputs.physics import theory
from liggghts_inputs.runs import single_contact
from liggghts_inputs.runs.collision import simulate
from liggghts_inputs.studies import fouling
from postprocess.collision import summarise


@pytest.fixture(scope="module")
def study():
    return fouling.Study(shipped_config())


@pytest.mark.parametrize("contact", ["plate", "particle"])
def test_the_thornton_ning_ode_sticks_at_the_closed_form_velocity_where_nothing_yields(study, contact):
    """Thornton & Ning (1998): elastic adhesive spheres stick below v_s = sqrt(2 W_s / m*), W_s the
    work that separates the JKR contact. A 52 um incident on the plate and on a 29 um bed particle:
    the bisection of the ODE's e(v) (theory.thornton_ning_restitution) gives that v_s to 1e-3, and
    below the speed at which the contact starts to yield."""
    p = single_contact.pair(study, "b2", contact, "thornton_ning")
    v_s = single_contact.ode_sticking_velocity("thornton_ning", p)
    assert v_s == pytest.approx(theory.sticking_velocity_jkr(p), rel=1e-3)
    assert v_s < theory.limiting_elastic_velocity(p)


def test_the_thesis_law_sticks_a_micron_contact_only_far_below_the_jkr_velocity(study):
    """The thesis law's adhesion is a constant force in contact, conservative where nothing yields:
    its micron contacts stick only through the plastic loss that adhesion itself causes (it yields a
    bronze contact at rest), so its critical velocity lies orders of magnitude below the JKR one
    (measured: 9.5 um/s against 3.5 mm/s for 52 on 29 um; this asserts below a hundredth) and is
    finite (a collision at a hundredth of the JKR velocity rebounds)."""
    p = single_contact.pair(study, "b2", "particle")
    v_s = single_contact.ode_sticking_velocity("gaebler", p)
    jkr = theory.sticking_velocity_jkr(p)
    assert 0 < v_s < 0.01 * jkr
    assert single_contact.ode_restitution("gaebler", p, 0.01 * jkr) > 0


@pytest.mark.engine
def test_the_engine_locates_thornton_ning_s_sticking_velocity(study, engine, tmp_path):
    """A 52 um incident on a 29 um bed particle under thornton_ning: the engine's collisions, bisected
    to 1 % of the speed (a body is free once apart, moving apart and without force: the neck pulls past
    touching), stick where the closed form says, to 2 %; above it, at the grid's speeds from 2 v_s up,
    the engine's e equals the ODE's to 0.01 (a hundredth of the Hertz contact time a step)."""
    p = single_contact.pair(study, "b2", "particle", "thornton_ning")
    s = single_contact.locate(
        "thornton_ning", p, "particle", tmp_path, 0.1, lambda col, d: simulate(col, d), summarise, points=5
    )
    assert s["sticking_velocity_engine_not_found"] is None
    assert s["sticking_velocity_engine_mps"] == pytest.approx(theory.sticking_velocity_jkr(p), rel=0.02)
    checked = 0
    for o in s["ode"]:
        r = next((r for r in s["runs"] if math.isclose(r["v_mps"], o["v_mps"], rel_tol=1e-5)), None)
        if r is not None and r["v_mps"] > 2 * s["sticking_velocity_ode_mps"]:
            assert r["restitution"] == pytest.approx(o["restitution"], abs=0.01), r
            checked += 1
    assert checked >= 3 and math.isfinite(s["yield_velocity_mps"])
