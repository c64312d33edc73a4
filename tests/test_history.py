"""Beds with a history (liggghts_inputs/studies/history.py; the press of
liggghts_inputs.runs.impact.Settling.press_include): a small poured bronze bed pressed under a lid by
the real engine, its contacts' yield against the theory of eq 4.20, and the press's bad input."""

import dataclasses
import math

import pytest
from helpers import settle
from test_fouling import small_config

from liggghts_inputs import config as configuration
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.impact import Settling
from liggghts_inputs.studies import fouling, history
from postprocess import fouling as pf


def pressed(stress: float) -> fouling.Study:
    """The small bed of the fouling tests (100 particles, 5 x 5 diameters), gamma as configured,
    pressed to ``stress`` [Pa]."""
    gamma = configuration.load()["materials"]["bronze"]["gamma"]
    return fouling.Study(
        small_config(gamma, beds={"small": {"particles": 100, "width": 5, "press": {"stress": stress}}})
    )


@pytest.fixture(scope="module")
def pressed_beds(engine, tmp_path_factory):
    root = tmp_path_factory.mktemp("history")
    out = {}
    for stress in (300.0, 1.0e4):
        st = pressed(stress).settling()
        s = settle(st, root / f"p{stress:g}")
        out[stress] = (st, s, pf.contact_history(st, s["run_dir"]))
    return out


@pytest.mark.engine
def test_the_lid_holds_the_consolidation_stress(pressed_beds):
    """The servo wall's steady state: the lid's force over the cell's area is the configured stress,
    to its proportional control's error (the bed creeps under it: 5 %); the bed is at rest and whole
    after the lid is removed."""
    for stress, (st, s, h) in pressed_beds.items():
        assert s["valid"], s
        assert h["press"]["stress_Pa"] == pytest.approx(stress, rel=0.05), h["press"]
        assert h["press"]["largest_stress_Pa"] <= 1.2 * stress
        assert st.press_force == pytest.approx(stress * (5 * st.bed.d) ** 2)


@pytest.mark.engine
def test_contacts_yield_as_the_load_they_carry_says(pressed_beds):
    """Eq 4.20: a contact of two of the bed's spheres yields once its repulsive force passes F_el,
    and adhesion loads it with F_adh at rest, so a load of F_el - F_adh more (3.6 uN for 29 um bronze)
    yields it. Under a stress sigma the mean contact of a packing carries pi d^2 sigma / (phi Z)
    (:func:`history.yield_stress_estimate`: the mean contact yields at about 2.5 kPa). At 300 Pa,
    an eighth of that, a contact carrying even four times the mean load stays elastic; only the few
    that adhesion alone had loaded close to their limit can yield (the smallest pairs: F_adh grows
    with R*, F_el with R*^2; the fresh bed's largest overlap is 0.90 of the limit): at most 2 %. At
    10 kPa, four times it, the mean contact yields: more than half of the contacts must have."""
    st, s, h = pressed_beds[300.0]
    study = pressed(300.0)
    estimate = history.yield_stress_estimate(study, 0.6, 3.0)
    assert 1.5e3 < estimate < 4e3
    assert 4 * 300.0 < estimate
    assert h["history"]["yielded_share"] <= 0.02, h["history"]
    assert h["history"]["max_overlap_over_elastic_limit"]["q99"] < 1.0
    st, s, h = pressed_beds[1.0e4]
    assert 1.0e4 > 4 * estimate * 0.9
    assert h["history"]["yielded_share"] > 0.5, h["history"]
    assert h["history"]["max_overlap_over_elastic_limit"]["q50"] > 1.0
    # the histogram counts every contact once
    assert sum(h["history"]["histogram"]["counts"]) == h["history"]["contacts"]


def test_a_press_needs_a_periodic_poured_bed_and_positive_settings():
    """Bad input stops before any run, saying what is wrong: a negative stress, a lid that does not
    move, and a lid over a bed with side walls (the lid spans the periodic cell)."""
    st = pressed(1000.0).settling()
    with pytest.raises(InputError, match="press: stress = -1.0 Pa"):
        Settling(**{**st.__dict__, "press_stress": -1.0})
    with pytest.raises(InputError, match="press: speed = 0.0: must be > 0"):
        Settling(**{**st.__dict__, "press_speed": 0.0})
    walled = dataclasses.replace(st.bed, container="walls", depth=5)
    with pytest.raises(InputError, match="a lid presses a poured bed periodic in x and y"):
        Settling(**{**st.__dict__, "bed": walled})
    assert not math.isnan(st.press_force)


def test_the_study_names_its_entries_and_keeps_them_out_of_the_variants_table():
    """Every entry of fouling.history is a variant with a pressed bed (main excepted), checked with
    the study; none of them is run by the fouling study's own variants table (`make studies`)."""
    study = fouling.Study(configuration.load())
    stresses = history.stresses(study)
    assert stresses["main"] == 0.0
    assert all(s > 0 for e, s in stresses.items() if e != "main")
    assert not set(history.entries(study)) - {"main"} & set(study.table_variants())
    bad = configuration.load()
    bad["fouling"]["history"]["entries"].append("no_such_entry")
    with pytest.raises(InputError, match="history.entries: 'no_such_entry' is not in fouling.variants"):
        fouling.Study(bad)
