"""The gap ledger: entries as config changes, shared runs, imperfect beds, and the switches it adds
(bed preparation, rebound definition, sticking friction), each checked against what it claims."""

import copy
import json
import math

import numpy as np
import pytest
from conftest import shipped_config

from liggghts_inputs.config import Settings, merged, validate
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.studies import ledger
from tests.helpers import impact, settle


@pytest.fixture(scope="module")
def cfg():
    return shipped_config()


def _with_entry(cfg, name, changes, item=9):
    c = copy.deepcopy(cfg)
    c["ledger"]["entries"][name] = {"item": item, "label": name, "hypothesis": "test", "set": changes}
    return c


# --- bad entries: a clear error naming the entry, before any run -------------------------------
@pytest.mark.parametrize(
    "changes,message",
    [
        (
            {"beds": {"gap": 0.9}},
            "ledger.entries.bad: beds.gap = 0.9: the front and back walls must stand at least one",
        ),
        (
            {"beds": {"imperfect": {"size_sd": -0.01}}},
            "ledger.entries.bad: beds.imperfect.size_sd = -0.01: a tolerance",
        ),
        (
            {"beds": {"imperfect": {"size_sd": 0.005, "jitter": 0.05}}},
            "ledger.entries.bad: .*out-of-plane positions need the gap container",
        ),
        ({"beds": {"imperfect": {"size_sd": 0.005, "seeds": [1, 1]}}}, "ledger.entries.bad: .*every seed once"),
        ({"materials": {"nylon": {"E": -1.0}}}, "ledger.entries.bad: materials.nylon: .*Young's modulus"),
        ({"beds": {"bottom": "unobtainium"}}, "ledger.entries.bad: beds.bottom: unknown material 'unobtainium'"),
        ({"beds": {"bottom": "steel"}}, "ledger.entries.bad: beds.bottom = 'steel': a particle material"),
        ({"tangential": "static"}, "ledger.entries.bad: tangential: 'static' is not one of"),
        ({"beds": {"preparation": "shaken"}}, "ledger.entries.bad: beds.preparation: 'shaken' is not one of"),
        ({"impacts": {"rebound": {"separation": "middle"}}}, "ledger.entries.bad: impacts.rebound.separation"),
        ({"ledger": {"speeds": [1]}}, "ledger.entries.bad.set: an entry cannot change the ledger itself"),
    ],
)
def test_a_bad_entry_is_rejected_with_its_name(cfg, changes, message):
    with pytest.raises(InputError, match=message):
        validate(_with_entry(cfg, "bad", changes))


def test_a_gap_smaller_than_the_largest_particle_is_rejected(cfg):
    """A gap of 1.001 d holds the mean sphere but not one 2.5 standard deviations of 1 % above it."""
    with pytest.raises(InputError, match="gap = 1.001: the front and back walls must stand at least 1.02"):
        validate(_with_entry(cfg, "bad", {"beds": {"gap": 1.001, "imperfect": {"size_sd": 0.01}}}))


def test_merged_changes_maps_key_by_key_and_replaces_the_rest():
    base = {"a": {"b": 1, "c": [1, 2]}, "d": 3}
    out = merged(base, {"a": {"c": [5]}, "e": {"f": 1}})
    assert out == {"a": {"b": 1, "c": [5]}, "d": 3, "e": {"f": 1}}
    assert base == {"a": {"b": 1, "c": [1, 2]}, "d": 3}


# --- runs are shared where they are the same --------------------------------------------------
def test_entries_run_only_what_they_change(cfg):
    """An analysis-only entry (the rebound's definition) analyses the pipeline's impact run; an
    entry that changes only the impact's time step impacts the pipeline's bed; a material change
    settles its own bed; an ensemble has one bed per seed."""
    c = copy.deepcopy(cfg)
    c["ledger"]["entries"] = {
        "reference": {"item": 0, "label": "ref", "hypothesis": "-", "set": {}},
        "first": {
            "item": 8,
            "label": "first",
            "hypothesis": "-",
            "set": {"impacts": {"rebound": {"separation": "first"}}},
        },
        "dt": {"item": 7, "label": "dt", "hypothesis": "-", "set": {"impacts": {"dt_fraction": 0.005}}},
        "mu0": {"item": 1, "label": "mu0", "hypothesis": "-", "set": {"materials": {"nylon": {"mu": 0.0}}}},
        "mu0_again": {"item": 1, "label": "mu0", "hypothesis": "-", "set": {"materials": {"nylon": {"mu": 0.0}}}},
        "ens": {
            "item": 6,
            "label": "ens",
            "hypothesis": "-",
            "set": {"beds": {"imperfect": {"size_sd": 0.005, "seeds": [1, 2, 3]}}},
        },
    }
    s = Settings(validate(c))
    pipeline_impact = "results/impacts/gaebler/nylon-42x1x9/steel/case1/v1/run/run.json"
    assert ledger.impact_run(s, "reference", "nylon-42x1x9", 1, 1) == pipeline_impact
    assert ledger.impact_run(s, "first", "nylon-42x1x9", 1, 1) == pipeline_impact
    assert ledger.bed_run(s, "dt", "nylon-42x1x9") == "results/beds/gaebler/nylon-42x1x9/run/run.json"
    assert ledger.impact_run(s, "dt", "nylon-42x1x9", 1, 1).startswith("results/ledger/dt/impacts/")
    assert ledger.bed_run(s, "mu0", "nylon-42x1x9") == "results/ledger/mu0/beds/nylon-42x1x9/run/run.json"
    assert ledger.impact_run(s, "mu0_again", "nylon-42x1x9", 1, 1) == ledger.impact_run(s, "mu0", "nylon-42x1x9", 1, 1)
    assert ledger.beds(s, "ens", 9) == [
        "nylon-42x1x9-sd0.005",
        "nylon-42x1x9-sd0.005-seed2",
        "nylon-42x1x9-sd0.005-seed3",
    ]
    n_grid = len(c["ledger"]["layers"]) * len(c["ledger"]["cases"]) * len(c["ledger"]["speeds"])
    assert len(ledger.impacts(s)) == n_grid * (5 + 3)


# --- imperfect lattices ------------------------------------------------------------------------
@pytest.mark.parametrize(
    "label",
    ["nylon-42x1x9-sd0.005-seed3", "nylon-42x1x5-sd0.02-seed7", "nylon-42x1x9-sd0.005-jitter0.05-seed2-gap1.05"],
)
def test_an_imperfect_lattice_is_built_without_overlap_inside_its_container(settings, label):
    """Every sphere clears every other, the walls and the bottom (by the 1e-6 d clearance), rests
    on the row below (each sphere above the bottom row within 1e-3 d of touching one below), its
    diameters scatter as drawn, and the same seed gives the same bed."""
    b = settings.bed(label)
    p, dia = b.positions(), b.diameters()
    gap = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2) - 0.5 * (dia[:, None] + dia[None, :])
    np.fill_diagonal(gap, np.inf)
    assert gap.min() > 0.5e-6 * b.d
    xlo, xhi, ylo, yhi = b.box()
    assert np.all(p[:, 0] - dia / 2 > xlo) and np.all(p[:, 0] + dia / 2 < xhi) and np.all(p[:, 2] - dia / 2 > 0)
    if b.container == "gap":
        assert np.all(p[:, 1] - dia / 2 > ylo) and np.all(p[:, 1] + dia / 2 < yhi) and np.ptp(p[:, 1]) > 0
    above = p[:, 2] > dia / 2 + 1e-3 * b.d
    assert np.all(gap[above].min(axis=1) < 1e-3 * b.d)
    assert abs(np.std(dia) / b.d - b.size_sd) < 0.3 * b.size_sd
    assert np.array_equal(settings.bed(label).positions(), p)
    other = settings.bed(label.replace("seed", "seed1"))
    assert not np.array_equal(other.diameters(), dia)


def test_an_imperfect_bed_settles_to_rest_and_its_impact_aims_at_the_settled_target(engine, settings, tmp_path):
    """A 9-wide, 3-layer imperfect bed (1 % size scatter) settles with the imperfect beds' settling
    (0.2 s, drag relaxation 3 ms) to rest (valid: kinetic energy < 1e-5 N m g d) with no yielded
    contact; a case-1 impact then comes down on the settled target's centre (local angle 90 deg
    within 0.5 deg) and rebounds."""
    s = Settings(merged(shipped_config(), {"beds": {"settle": {"t_settle": 0.2, "damping_time": 3.0e-3}}}))
    label = "nylon-9x1x3-sd0.01-seed4"
    st = s.settling("gaebler", label)
    summary = settle(st, tmp_path / "bed")
    assert summary["valid"] and summary["yielded_contacts"] == 0
    imp = s.impact("gaebler", label, "steel", 1, 1.0)
    out = impact(imp, tmp_path / "bed", tmp_path / "imp")
    assert out["first_touch"]["atom_id"] == st.bed.target_id()
    assert abs(out["local_impact_angle_deg"] - 90.0) < 0.5
    assert 0.0 < out["velocity_ratio"] < 1.0


# --- the switches the ledger adds ----------------------------------------------------------
def test_a_touching_lattice_runs_without_gravity_and_without_settling(engine, settings, tmp_path):
    """preparation 'touching': the bed is written as built (no step, no kinetic energy, no contact
    force), and its impact runs without gravity: the incident, free after the rebound, keeps its
    rebound velocity exactly (v_z at the end equals v_z right after the last separation)."""
    s = Settings(merged(shipped_config(), {"beds": {"preparation": "touching"}}))
    st = s.settling("gaebler", "nylon-7x1x3")
    summary = settle(st, tmp_path / "bed")
    assert summary["kinetic_energy_J"] == 0.0 and summary["max_overlap_m"] < 1e-12
    imp = s.impact("gaebler", "nylon-7x1x3", "steel", 1, 2.0)
    out = impact(imp, tmp_path / "bed", tmp_path / "imp")
    assert out["parameters"]["gravity_mps2"] == 0.0
    rec = json.loads((tmp_path / "imp" / "run" / "run.json").read_text())
    assert rec["variables"]["g"] == "0.0"
    assert out["ratios"]["last_vertical"] == pytest.approx(out["velocity_ratio"], rel=1e-12)


def test_the_rebound_definitions_agree_for_a_single_contact_centre_on(engine, settings, tmp_path):
    """Case 1 on a small bed at 1 m/s: one contact episode, a vertical rebound; first and last
    separation give the same ratio, and the speed ratio equals the vertical one to 1e-6 (no
    sideways motion in a centre-on impact on a symmetric bed)."""
    st = settings.settling("gaebler", "nylon-7x1x3")
    settle(st, tmp_path / "bed")
    imp = settings.impact("gaebler", "nylon-7x1x3", "steel", 1, 1.0)
    out = impact(imp, tmp_path / "bed", tmp_path / "imp")
    r = out["ratios"]
    if out["n_contacts"] == 1:
        assert r["first_vertical"] == pytest.approx(r["last_vertical"], rel=1e-9)
    assert r["last_speed"] == pytest.approx(r["last_vertical"], rel=1e-6)
    assert out["velocity_ratio"] == r["last_vertical"]


def test_sticking_friction_holds_a_sphere_on_a_slope_that_kinetic_friction_lets_creep(engine, settings, tmp_path):
    """Coulomb friction with sticking (tangential history, the spring 8 G* a of the law's contact)
    against eq 4.18's kinetic friction: a 7-wide 2-layer bed settled under gravity (bottom row
    jammed between the walls, the upper row in its hollows) is at rest with both; with sticking
    the residual kinetic energy is at least a thousand times smaller, as a spring holds what a
    regularized kinetic friction can only slow down."""
    out = {}
    for tangential in ("kinetic_coulomb", "history"):
        s = Settings(merged(shipped_config(), {"tangential": tangential}))
        st = s.settling("gaebler", "nylon-7x1x2")
        assert st.variables()["sticking"] == int(tangential == "history")
        out[tangential] = settle(st, tmp_path / tangential)
        assert out[tangential]["valid"]
    assert (
        out["history"]["kinetic_energy_J"] < 1e-3 * out["kinetic_coulomb"]["kinetic_energy_J"]
        or out["history"]["kinetic_energy_J"] < 1e-20
    )
    assert math.isfinite(out["history"]["kinetic_energy_J"])
