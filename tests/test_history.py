"""Beds with a history (liggghts_inputs/studies/history.py; the press of
liggghts_inputs.runs.impact.Settling.press_include): a small poured bronze bed pressed under a lid by
the real engine, its contacts' yield against the theory of eq 4.20, and the press's bad input."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import shipped_config
from helpers import settle
from test_fouling import small_config

from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.impact import Settling, simulate_impact
from liggghts_inputs.studies import fouling, history
from postprocess import fouling as pf
from postprocess.dump import dump_file, read_dump


def pressed(stress: float) -> fouling.Study:
    """The small bed of the fouling tests (100 particles, 5 x 5 diameters), gamma as configured,
    pressed to ``stress`` [Pa]."""
    gamma = shipped_config()["materials"]["bronze"]["gamma"]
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
def test_a_tilted_incident_starts_with_its_drawn_velocity(pressed_beds, tmp_path):
    """The deck sets the incident's velocity to the member's draw: its first dumped step moves with
    (vx, vy, -v) to the step's gravity and the deck's printed precision (1e-6 relative)."""
    st, s, _ = pressed_beds[300.0]
    gamma = shipped_config()["materials"]["bronze"]["gamma"]
    cfg = small_config(gamma, beds={"small": {"particles": 100, "width": 5, "press": {"stress": 300.0}}})
    cfg["fouling"]["incidence"] = {"spread_deg": 10.0}
    cfg["fouling"]["impact"] = {**cfg["fouling"]["impact"], "incident_every": 1, "t_max": 2.0e-6, "t_free": 1.0e-6}
    study = fouling.Study(cfg)
    assert study.settling().parameters() == st.parameters()  # the fixture's bed
    imp = study.impact("b2", 0.5, 1)
    run_dir = simulate_impact(imp, Path(s["run_dir"]), tmp_path / "run")
    inc = read_dump(dump_file(run_dir, "dump.incident"))
    first = {k: float(inc[k][0][0]) for k in ("vx", "vy", "vz")}
    assert first["vx"] == pytest.approx(imp.lateral[0], rel=1e-6)
    assert first["vy"] == pytest.approx(imp.lateral[1], rel=1e-6)
    assert first["vz"] == pytest.approx(-0.5, rel=1e-3)
    assert 1.0 < imp.incidence_deg < 40.0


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
    study = fouling.Study(shipped_config())
    stresses = history.stresses(study)
    assert stresses["main"] == 0.0
    assert all(s > 0 for e, s in stresses.items() if e != "main")
    assert not set(history.entries(study)) - {"main"} & set(study.table_variants())
    bad = shipped_config()
    bad["fouling"]["history"]["entries"].append("no_such_entry")
    with pytest.raises(InputError, match="history.entries: 'no_such_entry' is not in fouling.variants"):
        fouling.Study(bad)


def test_the_plane_is_a_grid_of_variants_that_share_one_bed_per_stress():
    """The calibration plane expands into one variant per surface energy factor, stress and batch:
    each scales the surface energy of the bed's and the bottom's material by its factor and presses
    the configured bed to its stress; the batches of a point share one bed (the strictest rest
    limit's first), and none of them is in the variants table."""
    cfg = shipped_config()
    plane = cfg["fouling"]["history"]["plane"]
    study = fouling.Study(cfg)
    points = history.plane_points(study)
    assert len(points) == len(plane["gamma"]) * len(plane["stress"]) * len(plane["batches"])
    assert len(study.generated) == len(points)
    gamma0 = cfg["materials"]["bronze"]["gamma"]
    beds = set()
    for p in points:
        v = study.variant_study(p["variant"])
        assert v.material.gamma == pytest.approx(p["gamma_factor"] * gamma0, rel=1e-12)
        assert v.bottom.gamma == pytest.approx(p["gamma_factor"] * gamma0, rel=1e-12)
        assert v.settling().press_stress == p["stress_Pa"]
        assert v.map_batches == [p["batch"]] and v.speeds == sorted(plane["batches"][p["batch"]]["speeds"])
        beds.add(study.bed_run(p["variant"], v.f["bed"]))
    assert len(beds) == len(plane["gamma"]) * len(plane["stress"])
    assert not set(study.generated) & set(study.table_variants())
    assert history.plane_name("b2", 0.25, 2.5e6) == "plane_b2_g25_s2p5M"


@pytest.mark.parametrize(
    "change,message",
    [
        ({"gamma": [0.5, -1.0]}, r"history.plane.gamma = \[0.5, -1.0\]: distinct numbers > 0"),
        ({"stress": [1e6, 1e6]}, r"history.plane.stress = \[1000000.0, 1000000.0\]: distinct numbers > 0"),
        ({"calibrate": "b9"}, r"history.plane.calibrate = 'b9': not one of the plane's batches"),
        ({"batches": {"b9": {"speeds": [0.5], "ensemble": 2}}}, r"history.plane.batches.b9: not in fouling.batches"),
    ],
)
def test_a_bad_plane_is_refused_with_its_key(change, message):
    cfg = shipped_config()
    cfg["fouling"]["history"]["plane"].update(change)
    if "batches" in change:
        cfg["fouling"]["history"]["plane"]["calibrate"] = "b9"
    with pytest.raises(InputError, match=message):
        fouling.Study(cfg)


def test_the_plane_table_reads_each_observation_at_the_experiments_speed():
    """Each point's probability at the experiment's observed speeds (thesis 3.1.3): bounce at its
    onset and at its range's end, removal at its onset, with the Wilson interval; a plane whose
    speeds miss an observation is an error naming the key to fix."""
    import pandas as pd

    def impacts(rows):
        return pd.DataFrame(
            [
                {
                    "batch": "b2",
                    "v_mps": v,
                    "member": k,
                    "incident_diameter_m": 52e-6,
                    "incident": inc,
                    "removed": rem,
                    "outcome": inc if not rem else f"{inc}+removal",
                }
                for k, (v, inc, rem) in enumerate(rows, start=1)
            ]
        )

    rows = [(0.44, "bounce", 0)] * 1 + [(0.44, "stick", 0)] * 9 + [(0.53, "stick", 2)] * 5 + [(0.53, "stick", 0)] * 5
    rows += [(0.96, "bounce", 0)] * 3 + [(0.96, "stick", 0)] * 7
    point = {"variant": "x", "batch": "b2", "gamma_factor": 0.5, "gamma": 0.0135, "stress_Pa": 1e6}
    table = pf.plane_table({"x": impacts(rows)}, [point], level=0.1).set_index("observation")
    assert table.loc["bounce_onset", "p"] == pytest.approx(0.1) and table.loc["bounce_onset", "side"] == pytest.approx(
        0
    )
    assert table.loc["removal_onset", "p"] == pytest.approx(0.5) and table.loc["removal_onset", "v_mps"] == 0.53
    assert table.loc["bounce_end", "p"] == pytest.approx(0.3) and table.loc["bounce_end", "n"] == 10
    lo, hi = pf.wilson(3, 10)
    assert (table.loc["bounce_end", "p_lo"], table.loc["bounce_end", "p_hi"]) == pytest.approx((lo, hi))
    fit = pf.plane_fit(table.reset_index(), "b2", 0.1)
    assert fit["misfit"].iloc[0] == pytest.approx(0.0**2 + 0.4**2 + 0.2**2)
    with pytest.raises(ValueError, match=r"no impacts at 0.96 m/s, the experiment's bounce_end of b2"):
        pf.plane_table({"x": impacts([r for r in rows if r[0] != 0.96])}, [point], level=0.1)


def test_a_spread_incidence_tilts_each_member_by_its_own_draw():
    """With incidence.spread_deg s, member k's horizontal velocity components are normal with standard
    deviation v tan(s) (so its angle from the vertical is Rayleigh with mode s), the vertical speed
    stays the map's, the draw is the member's own (the same each time, other for another member), and
    the deck receives it; straight down (s = 0) the impact's variables and parameters are those of a
    study without the key. A spread outside [0, 30) degrees is refused."""
    cfg = shipped_config()
    straight = fouling.Study(cfg).variant_study("pressed1M")
    study = fouling.Study(cfg).variant_study("pressed1M_tilted")
    spread = study.f["incidence"]["spread_deg"]
    assert spread > 0
    v = 0.5
    lateral = np.array([study.lateral(7, 1, k, v) for k in range(1, 4001)])
    sd = v * math.tan(math.radians(spread))
    assert lateral.std(axis=0) == pytest.approx([sd, sd], rel=0.05)  # 4000 draws: the sd to about 2 %
    assert abs(lateral.mean()) < 4 * sd / math.sqrt(4000)
    imp = study.impact("b2", v, 3)
    assert imp.lateral == study.lateral(study.settling().bed.seed, 1, 3, v) != study.impact("b2", v, 4).lateral
    var = imp.variables()
    assert (float(var["vx"]), float(var["vy"]), float(var["v"])) == (*imp.lateral, v)
    assert imp.parameters()["incidence_deg"] == pytest.approx(math.degrees(math.atan(math.hypot(*imp.lateral) / v)))
    flat = straight.impact("b2", v, 3)
    assert "vx" not in flat.variables() and "incidence_deg" not in flat.parameters()
    cfg["fouling"]["incidence"] = {"spread_deg": 30.0}
    with pytest.raises(InputError, match=r"incidence.spread_deg = 30.0: the spread of a nominally normal incidence"):
        fouling.Study(cfg)


def test_a_pressed_beds_progress_counts_its_press(monkeypatch, tmp_path):
    """The progress line's whole (the time the deck simulates) holds the press and the relaxation,
    which are in an include the launcher's variables do not show: a 1 ms press would otherwise read
    as 83 % done before it starts."""
    from liggghts_inputs.runs import impact as runs

    seen = {}
    monkeypatch.setattr(runs, "run_deck", lambda *a, **kw: seen.update(kw) or tmp_path)
    monkeypatch.setattr(runs, "provenance", lambda *a, **kw: {})  # (the engine's record: not built here)
    st = pressed(1000.0).settling()
    runs.simulate_settling(st, tmp_path / "bed")
    assert seen["simulated"] == pytest.approx(st.t_settle + st.t_check + st.press_time + st.press_relax)
    fresh = fouling.Study(small_config(0.027)).settling()
    runs.simulate_settling(fresh, tmp_path / "fresh")
    assert seen["simulated"] is None
