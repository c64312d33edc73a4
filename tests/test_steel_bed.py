"""The 5x1x3 rectangular steel bed (thesis 4.2.3) and the bottom, real engine runs."""

import json

import pytest
from helpers import impact, settle

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError
from postprocess.steel_bed import analyse_history


@pytest.fixture(scope="module")
def steel_bed(settings, engine, tmp_path_factory):
    root = tmp_path_factory.mktemp("steel")
    sb = settings.cfg["steel_bed"]
    st = settings.settling("gaebler", sb["bed"])
    settle(st, root / "bed")
    hist = settings.impact("gaebler", sb["bed"], sb["incident"], 1, sb["v"], sequence="history")
    impact(hist, root / "bed", root / "history")
    reb = settings.impact("gaebler", sb["bed"], sb["incident"], 1, sb["v"])
    s = impact(reb, root / "bed", root / "rebound")
    return root, s, reb


def test_force_reaches_particle_2_after_the_target(settings, steel_bed):
    """The impulse travels down the column: the target-incident contact force peaks before the
    target-particle 2 force (thesis: 0.0255 ms, then 0.056 ms)."""
    root, _, _ = steel_bed
    h = analyse_history(settings, root / "history" / "summary.json")
    assert h["force_max_target_incident_s"] < h["force_max_target_particle2_s"]
    assert 0 < h["propagation_speed_mps"] < h["sound_speed_bar_mps"]


def test_incident_contact_lasts_longer_than_one_hertz_contact(settings, steel_bed):
    """Incident contact time (first contact to final separation) exceeds the steel-steel Hertz
    contact time at 2.7 m/s (eq 4.4): the target comes back up and hits the incident again."""
    _, s, reb = steel_bed
    tau = theory.hertz_contact_time(reb.pair, reb.v)
    assert s["last_separation_s"] - s["first_contact_s"] > tau
    assert s["n_contacts"] >= 2


def test_repeated_steel_bed_runs_agree_exactly(settings, steel_bed, tmp_path):
    root, s, reb = steel_bed
    again = impact(reb, root / "bed", tmp_path / "again")
    for key in ("velocity_ratio", "contacts", "last_separation_s", "bed_kinetic_energy_end_J"):
        assert again[key] == s[key]


def test_bad_bottoms_are_rejected(settings):
    cfg = dict(settings.cfg)
    from liggghts_inputs.config import validate

    for change, msg in (({"E": 0.0}, "Young's modulus must be > 0"), ({"nu": 0.5}, "Poisson ratio")):
        c = json.loads(json.dumps(cfg))
        c["materials"]["bottom_E1e6"].update(change)
        with pytest.raises(InputError, match=f"materials.bottom_E1e6: .*{msg}"):
            validate(c)
    with pytest.raises(InputError, match="bottom 'nylon' is a particle material"):
        settings.bed("nylon-42x1x9-on-nylon")
    with pytest.raises(InputError, match="unknown material 'foam'"):
        settings.bed("nylon-42x1x9-on-foam")


def test_events_are_defined_per_contact_episode(settings, steel_bed):
    """Fig 4.11's events as the thesis describes them: 'incident velocity zero' is a zero of the
    incident's v_z inside its first contact with the target, 'target hits the incident again' the
    start of their second contact. With the thesis law the incident leaves its first contact still
    moving down (the first contact takes nearly all its momentum), so it has no such zero, and the
    table says 'never' rather than quoting a later zero crossing from another contact."""
    root, _, _ = steel_bed
    h = analyse_history(settings, root / "history" / "summary.json")
    end1 = h["episode_ends_s"]["first target-incident contact ends"]
    again = h["events_s"]["target hits the incident again"]
    assert end1 is not None and again is not None and again > end1
    assert h["incident_velocity_after_first_contact_mps"] < 0
    assert h["events_s"]["incident velocity zero"] is None
    tz = h["events_s"]["target velocity zero"]
    assert tz is None or tz <= h["episode_ends_s"]["first target-particle 2 contact ends"]
