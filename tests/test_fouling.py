"""The fouling study (liggghts_inputs/studies/fouling.py, postprocess/fouling.py): the classifier on
hand-made states, a small poured bronze bed (pour, settling with the law's adhesion, impacts) run
by the real engine, and the study's checks of bad input."""

import json
import math

import numpy as np
import pytest
from conftest import shipped_config
from helpers import dump, settle

from liggghts_inputs import config as configuration
from liggghts_inputs.engine.launch import read_log
from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.runs.impact import simulate_impact
from liggghts_inputs.studies import fouling
from postprocess import fouling as pf
from postprocess.dump import read_dump

D = 29.0e-6  # the bed's mean diameter (batch b1)


def small_config(gamma=0.01, **fouling_changes):
    """The shipped config with a small bed (100 particles in a 5 x 5 diameter periodic cell), the two
    smaller batches, two speeds and two impacts a speed."""
    cfg = shipped_config()
    for m in ("bronze", "bronze_plate"):
        cfg["materials"][m]["gamma"] = gamma
    f = cfg["fouling"]
    f.update(
        {
            "beds": {"small": {"particles": 100, "width": 5}},
            "bed": "small",
            "speeds": [0.05, 5.0],
            "ensemble": 2,
            "variants": {},
            "map_batches": None,
        }
    )
    f["batches"] = {k: f["batches"][k] for k in ("b1", "b2")}
    f["picture"] = {"batch": "b2"}
    f["calibration"] = {**f["calibration"], "variants": []}
    f["sintered_figure"] = {"variants": []}
    f["mechanisms"] = {"entries": [], "sintered": []}
    f["history"] = {**f["history"], "entries": [], "plane": None, "best": None}
    f["bounce_picture"] = {"variant": "main", "batch": "b2", "frames": 4, "window": 3.0e-6}
    f.update(fouling_changes)
    return cfg


@pytest.fixture(scope="module")
def small(engine, tmp_path_factory):
    study = fouling.Study(small_config())
    root = tmp_path_factory.mktemp("fouling")
    s = settle(study.settling(), root / "bed")
    return study, root, s


# --- the classifier on hand-made states -------------------------------------------------------
def state(atoms):
    """atoms: (type, x, y, z, r, vz) -> the arrays classify reads (mass of bronze spheres)."""
    a = np.array(atoms, dtype=float)
    r = a[:, 4]
    return {
        "id": np.arange(1, len(a) + 1),
        "type": a[:, 0],
        "x": a[:, 1],
        "y": a[:, 2],
        "z": a[:, 3],
        "radius": r,
        "mass": 8960 * 4 / 3 * np.pi * r**3,
        "vx": 0 * r,
        "vy": 0 * r,
        "vz": a[:, 5],
    }


R = 0.5 * D
RISE = 1.0 * D  # classify.rise = 1 bed diameter
G = 9.81
V_LEAVE = math.sqrt(2 * G * RISE) * 1.5  # fast enough to rise more than RISE
BED = [(1, 0.0, 0.0, R * 0.999, R, 0.0), (1, 2 * R * 0.999, 0.0, R * 0.999, R, 0.0)]  # two on the plate, touching


def test_a_particle_resting_on_the_bed_sticks():
    s = state(BED + [(2, 0.0, 0.0, 3 * R * 0.999, R, 0.0)])
    out = pf.classify(s, (None, None), G, RISE)
    assert out["outcome"] == "stick" and out["removed"] == 0 and out["incident_in_bed"]


def test_a_particle_leaving_upwards_bounces_and_a_slow_one_falls_back():
    """Out of contact, v_z^2 / 2g >= rise: it has left (bounce); slower, it will fall back (stick)."""
    fast = pf.classify(state(BED + [(2, 0.0, 0.0, 5 * R, R, V_LEAVE)]), (None, None), G, RISE)
    assert fast["outcome"] == "bounce" and fast["removed"] == 0
    slow = pf.classify(state(BED + [(2, 0.0, 0.0, 5 * R, R, 0.5 * math.sqrt(2 * G * RISE))]), (None, None), G, RISE)
    assert slow["outcome"] == "stick" and not slow["incident_in_bed"]
    down = pf.classify(state(BED + [(2, 0.0, 0.0, 5 * R, R, -V_LEAVE)]), (None, None), G, RISE)
    assert down["outcome"] == "stick"


def test_a_bed_particle_launched_out_is_removed_and_one_carried_off_too():
    out = pf.classify(
        state(BED + [(1, 6 * R, 0.0, 4 * R, R, V_LEAVE), (2, 0.0, 0.0, 3 * R * 0.999, R, 0.0)]), (None, None), G, RISE
    )
    assert out["outcome"] == "stick+removal" and out["removed"] == 1 and out["removed_ids"] == [3]
    assert out["removed_mass_kg"] == pytest.approx(8960 * 4 / 3 * math.pi * R**3, rel=1e-12)
    # the incident leaving with a bed particle stuck to it: bounce, and that particle removed
    carried = state(BED + [(2, 0.0, 0.0, 6 * R, R, V_LEAVE), (1, 0.0, 0.0, 8 * R * 0.999, R, V_LEAVE)])
    out = pf.classify(carried, (None, None), G, RISE)
    assert out["outcome"] == "bounce+removal" and out["removed"] == 1 and out["carried_by_incident"] == 1
    # loose but slow: loosened, not removed
    loose = pf.classify(
        state(BED + [(1, 6 * R, 0.0, 4 * R, R, 0.0), (2, 0.0, 0.0, 3 * R * 0.999, R, 0.0)]), (None, None), G, RISE
    )
    assert loose["removed"] == 0 and loose["loosened"] == 1


def test_contacts_across_the_periodic_boundary_count():
    """A sphere touching the plate-bound sphere through the periodic side of a cell 10 R wide is in
    the bed; without the period it is not."""
    L = 10 * R
    s = state([(1, 0.2 * R, 0.0, R * 0.999, R, 0.0), (2, L - 1.0 * R, 0.0, 2.5 * R, R, 0.0)])
    assert pf.classify(s, (L, None), G, RISE)["incident_in_bed"]
    assert not pf.classify(s, (None, None), G, RISE)["incident_in_bed"]


def test_ensemble_tables():
    """Probabilities per batch and speed with 95 % Wilson intervals (they hold p, and 0/n and n/n
    give one-sided intervals), the observed ranges and the removal onset's kinetic energy."""
    rows = []
    for v, outs in ((0.1, ["stick"] * 4), (1.0, ["stick", "bounce", "bounce+removal", "stick+removal"])):
        for k, o in enumerate(outs, 1):
            rows.append(
                {
                    "batch": "b2",
                    "member": k,
                    "v_mps": v,
                    "incident_diameter_m": 52e-6,
                    "incident_kinetic_energy_J": 0.5 * 6.6e-10 * v * v,
                    "outcome": o,
                    "incident": o.split("+")[0],
                    "removed": int("removal" in o),
                    "loosened": 0,
                    "rebound_ratio": None,
                    "bed_kinetic_energy_end_J": 0.0,
                    "t_end_s": 1e-5,
                }
            )
    import pandas as pd

    reg = pf.regimes(pd.DataFrame(rows))
    lo = reg[reg.v_mps == 0.1].iloc[0]
    hi = reg[reg.v_mps == 1.0].iloc[0]
    assert lo.p_stick == 1.0 and lo.p_stick_hi == 1.0 and lo.p_stick_lo < 1.0
    assert hi.p_stick == hi.p_bounce == 0.25 and hi.p_removal == 0.5
    assert hi.p_removal_lo < 0.5 < hi.p_removal_hi
    ranges = pf.observed_ranges(reg).set_index("phenomenon")
    assert ranges.loc["stick", "dem_highest_mps"] == 1.0 and ranges.loc["removal", "dem_lowest_mps"] == 1.0
    assert ranges.loc["removal", "experiment_lowest_mps"] == 0.53
    onset = pf.removal_onset(pd.DataFrame(rows)).iloc[0]
    assert onset.dem_onset_speed_mps == 1.0 and onset.dem_kinetic_energy_J == pytest.approx(0.5 * 6.6e-10)


def test_batch_draws_are_seeded_and_truncated():
    study = fouling.Study(small_config())
    b = study.batch("b2")
    d = [b.diameter(1, 1, k) for k in range(1, 400)]
    assert d == [b.diameter(1, 1, k) for k in range(1, 400)]
    assert min(d) >= b.mean - 2.5 * b.sd and max(d) <= b.mean + 2.5 * b.sd
    assert np.mean(d) == pytest.approx(b.mean, rel=0.01) and np.std(d) == pytest.approx(b.sd, rel=0.15)
    assert fouling.log_speeds(0.05, 5.0, 5) == [0.05, 0.158, 0.5, 1.58, 5.0]


# --- the poured bed and impacts on it (real engine) --------------------------------------------
def adhesion_to_yield(gamma, R_star):
    """F_adh / F_el of a bronze pair (eqs 4.14, 4.17): at rest an adhesive contact is pulled in until
    k delta^1.5 = F_adh, so it yields under its own adhesion where this exceeds 1."""
    p = Pair(*(fouling.Study(small_config(gamma)).incident(4 * R_star) for _ in range(2)))
    return theory.adhesion_force(p) / theory.elastic_limit_force(p)


def test_the_poured_bed_is_at_rest_and_no_contact_yielded(small):
    """gamma = 0.01 J/m^2 pulls every contact in to F_adh / F_el <= 0.16 of the elastic limit (the
    bed's smallest pair; static, eq 4.14 vs 4.17), and the settling's near-critical drag keeps the
    pull-in's overshoot small: the bed comes to rest with every particle in it and no contact yielded,
    particle-particle or particle-plate, and at most 60 % of the smallest pair's elastic limit reached."""
    study, _, s = small
    small_r = 0.25 * min(study.bed().diameters())
    assert adhesion_to_yield(0.01, small_r) < 0.16
    assert s["valid"] and s["particles"] == 100
    assert s["kinetic_energy_J"] < study.rest_energy
    assert s["yielded_contacts"] == 0 and s["yielded_wall_contacts"] == 0
    assert s["contacts"] > 100 and s["wall_contacts"] > 5
    pair = Pair(*(study.incident(min(study.bed().diameters())) for _ in range(2)))
    assert s["max_history_overlap_m"] < 0.6 * theory.elastic_limit_overlap(pair)


def test_above_the_threshold_the_law_yields_under_its_own_adhesion(engine, tmp_path):
    """gamma = 0.15 J/m^2 gives F_adh > F_el for every pair of the bed (largest: 1.6): a contact at
    rest must yield, so (nearly) every contact of the settled bed has (a consequence of eqs 4.8-4.13)."""
    study = fouling.Study(small_config(0.15))
    big_r = 0.25 * max(study.bed().diameters())
    assert adhesion_to_yield(0.15, big_r) > 1.5
    s = settle(study.settling(), tmp_path / "bed")
    assert s["yielded_contacts"] >= 0.95 * s["contacts"] > 100


def test_slow_impact_sticks_and_fast_one_removes(small):
    """52 um at 0.05 m/s stops in the bed (no particle leaves); at 5 m/s particles are knocked out.
    The run is the real engine's; the classification reads its final state. The slow run ends once
    its outcome is decided: the incident has come down to below the quiet speed (half the speed that
    lifts a body one bed diameter, so that it has a quarter of the energy it would need to leave)."""
    study, root, _ = small
    out = {}
    for v in (0.05, 5.0):
        imp = study.impact("b2", v, 1)
        run = simulate_impact(imp, root / "bed" / "run", root / f"v{v}" / "run")
        out[v] = pf.summarise(imp, run, rise=study.f["classify"]["rise"])
    assert out[0.05]["outcome"] == "stick" and out[0.05]["incident_in_bed"]
    quiet = study.impact("b2", 0.05, 1).quiet_speed
    assert quiet > 0
    assert abs(out[0.05]["incident_vz_mps"]) < quiet
    assert out[5.0]["removed"] >= 1 and "removal" in out[5.0]["outcome"]
    assert out[5.0]["parameters"]["batch"] == "b2" and out[5.0]["provenance"]


def test_the_engine_checks_the_time_step_of_every_fouling_impact(small, tmp_path):
    """LIGGGHTS's fix check/timestep/gran runs in every fouling impact and its fractions reach the
    run's record and summary. Its Rayleigh time is pi r sqrt(rho / G) / (0.1631 nu + 0.8766) of the
    smallest particle (G = E / 2(1 + nu)): the fraction must be dt over it, to 1e-6. Its Hertz time
    is estimated at twice the fastest speed, at least the impact's, for each particle against itself;
    the study's step is 0.05 of the Hertz contact time (eq 4.4) of the smallest bed pair at 5 m/s, so
    the check must find a contact resolved by more than ten steps, and no atom moving a skin a step."""
    study, root, _ = small
    imp = study.impact("b1", 0.5, 1)
    run = simulate_impact(imp, root / "bed" / "run", tmp_path / "run")
    s = pf.summarise(imp, run, rise=study.f["classify"]["rise"])
    check = s["time_step_check"]
    assert "timestep.txt" in json.loads((run / "run.json").read_text())["printed"]
    m = study.material
    r_min = 0.5 * min(min(study.bed().diameters()), imp.projectile.d)
    shear = m.E / (2.0 * (1.0 + m.nu))
    rayleigh = math.pi * r_min * math.sqrt(m.rho / shear) / (0.1631 * m.nu + 0.8766)
    assert check["rayleigh_fraction"] == pytest.approx(imp.dt / rayleigh, rel=1e-6)
    assert 0.0 < check["hertz_fraction"] < 0.1
    assert 0.0 <= check["skin_fraction"] < 1.0


def test_sintered_necks_change_the_impact_on_the_same_bed(small, tmp_path):
    """The same settled bed and the same 5 m/s impact, once powdery and once with every contact of the
    bed sintered at the start (X/D 0.24, sinter.in): every bed particle is flagged for the one step,
    and the outcome differs (in this 100-particle bed the necks hold the struck region together and
    more particles leave with it). Fails if the deck's sintering or the law's necks do nothing; the
    neck itself is checked against its closed form in tests/test_neck.py."""
    study, root, _ = small
    sintered = fouling.Study(small_config(sinter={"neck_ratio": 0.24, "layer": None}))
    assert sintered.settling().parameters() == study.settling().parameters()  # the same bed
    out = {}
    for name, st in (("powdery", study), ("sintered", sintered)):
        imp = st.impact("b2", 5.0, 1)
        run = simulate_impact(imp, root / "bed" / "run", tmp_path / name / "run")
        out[name] = pf.summarise(imp, run, rise=st.f["classify"]["rise"], reach=st.classify_reach)
    assert out["sintered"]["parameters"]["neck_ratio"] == 0.24
    assert out["sintered"]["classification"]["contact_reach"] > 0
    log = read_log(tmp_path / "sintered" / "run")
    assert f"{study.bed().n_particles} settings made for property/atom" in log
    assert "settings made for property/atom" not in read_log(tmp_path / "powdery" / "run")
    assert out["powdery"]["removed"] >= 1
    assert (out["sintered"]["removed"], out["sintered"]["loosened"]) != (
        out["powdery"]["removed"],
        out["powdery"]["loosened"],
    )


def test_a_fixed_seed_repeats_the_impact_bit_for_bit(small, tmp_path):
    study, root, _ = small
    imp = study.impact("b1", 0.05, 2)
    a = simulate_impact(imp, root / "bed" / "run", tmp_path / "a" / "run")
    b = simulate_impact(imp, root / "bed" / "run", tmp_path / "b" / "run")
    fa, fb = read_dump(dump(a.parent, "dump.final")), read_dump(dump(b.parent, "dump.final"))
    for c in ("x", "y", "z", "vx", "vy", "vz"):
        assert np.array_equal(fa[c], fb[c])
    other = study.impact("b1", 0.05, 1)
    assert (other.projectile.d, other.start()[:2]) != (imp.projectile.d, imp.start()[:2])


# --- bad input -----------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "change,message",
    [
        ({"beds": {"small": {"particles": 100, "width": 3}}}, "is larger than half the bed's width"),
        ({"speeds": [0.5, 0.0]}, "speeds[1] = 0.0 m/s: an impact speed must be > 0"),
        ({"speeds": {"min": -1.0, "max": 5.0, "n": 3}}, "speeds.min = -1.0 m/s"),
        ({"ensemble": 0}, "ensemble = 0: an ensemble needs at least one impact"),
        ({"batches": {}}, "batches: no incident batch"),
        ({"bed_batch": "b9"}, "batch 'b9': not in fouling.batches"),
        ({"material": "unobtainium"}, "material: unknown material 'unobtainium'"),
        ({"bottom": "bronze"}, "bottom 'bronze' is a particle material"),
        ({"batches": {"b1": {"mean": 29e-6, "sd": 20e-6}}}, "sd = 2e-05 m"),
        ({"friction_load": "half"}, "friction_load 'half'"),
        ({"map_batches": ["b7"]}, "batch 'b7': not in fouling.batches"),
        (
            {
                "calibration": {
                    "batch": "b2",
                    "speed": 0.53,
                    "phenomenon": "removal",
                    "probability": 0.1,
                    "variants": ["nope"],
                }
            },
            "calibration.variants: 'nope' is not in fouling.variants",
        ),
        ({"dt_speed": 1.0}, "dt_speed = 1.0 m/s: the time step must resolve the fastest impact, 5 m/s"),
        ({"sinter": {"neck_ratio": 1.2, "layer": None}}, "sinter.neck_ratio: neck ratio X/D = 1.2 must lie in (0, 1)"),
        ({"sinter": {"neck_ratio": 0.0, "layer": None}}, "sinter.neck_ratio: neck ratio X/D = 0.0 must lie in (0, 1)"),
        ({"sinter": {"neck_ratio": 0.24, "layer": -1.0}}, "sinter.layer = -1.0: the sintered top layer's thickness"),
        (
            {"sinter": {"neck_ratio": None, "layer": 2.0}},
            "sinter.layer = 2.0: a sintered layer needs sinter.neck_ratio",
        ),
        ({"sintered_figure": {"variants": ["nope"]}}, "sintered_figure.variants: 'nope' is not in fouling.variants"),
        ({"mechanisms": {"entries": ["main", "nope"]}}, "mechanisms.entries: 'nope' is not in fouling.variants"),
        ({"edges": {"variants": ["main", "nope"]}}, "edges.variants: 'nope' is not in fouling.variants"),
        ({"bed_yields": "no"}, "bed_yields = 'no': true or false"),
    ],
)
def test_bad_input_is_refused_before_any_run(change, message):
    with pytest.raises(InputError) as err:
        fouling.Study(small_config(**change), where="test.yaml")
    assert message in str(err.value) and "test.yaml: fouling" in str(err.value)


def test_a_bad_pour_friction_is_refused():
    cfg = small_config()
    cfg["fouling"]["pour"]["mu"] = -0.1
    with pytest.raises(InputError, match="pour.mu = -0.1: the pour's friction coefficient must be >= 0"):
        fouling.Study(cfg, where="test.yaml")


def test_the_bulk_solid_fraction_of_a_simple_cubic_packing_is_pi_over_6():
    """Spheres of radius r on a simple cubic lattice of spacing 2r fill pi/6 of space; the slab 2r
    from the floor and the top spans whole lattice periods, so the exact sphere-slab volumes give
    pi/6 to 1e-12."""
    r, n = 1.0e-5, 6
    g = (2 * np.arange(n) + 1) * r
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    frac = pf.bulk_solid_fraction(z.ravel(), np.full(z.size, r), (2 * r * n) ** 2, 2 * r)
    assert frac == pytest.approx(np.pi / 6, rel=1e-12)


def test_a_bad_impact_or_variant_is_refused(small):
    study = small[0]
    with pytest.raises(InputError, match=r"impact speed -0.5 m/s: must lie in \(0, 50\] m/s"):
        study.impact("b1", -0.5, 1)
    with pytest.raises(InputError, match="member 3: the ensemble counts 1 .. 2"):
        study.impact("b1", 0.5, 3)
    cfg = small_config(variants={"bad": {"label": "x", "set": {"beds": {}}}})
    with pytest.raises(InputError, match="variants.bad.set: a variant changes materials and fouling keys only"):
        fouling.Study(cfg)


def test_variants_that_settle_a_bed_the_same_share_its_run():
    """A variant that changes only the impacts (speeds, necks) uses the first variant's settled bed if
    that bed was judged at rest by the same or a stricter limit; one that changes its settling (the
    pour, a material) or asks for a stricter limit settles its own."""
    cfg = small_config(
        variants={
            "necks": {"set": {"fouling": {"sinter": {"neck_ratio": 0.24}}}},
            "faster": {"set": {"fouling": {"speeds": [0.5, 5.0]}}},
            "slower": {"set": {"fouling": {"speeds": [0.01, 5.0]}}},
            "sticky": {"set": {"materials": {"bronze": {"gamma": 0.02}}}},
            "sticky_necks": {
                "set": {"materials": {"bronze": {"gamma": 0.02}}, "fouling": {"sinter": {"neck_ratio": 0.24}}}
            },
            "slow_relax": {"set": {"fouling": {"pour": {"relax_fall_times": 20.0}}}},
        }
    )
    study = fouling.Study(cfg)
    run = "results/fouling/{}/beds/small/run/run.json"
    assert study.bed_run("main", "small") == run.format("main")
    assert study.bed_run("necks", "small") == run.format("main")
    # the lowest speed sets the rest energy, the limit of the bed's validity: a higher one accepts the
    # bed main judged at rest, a lower one (a slower, gentler incident) judges its own
    assert study.variant_study("faster").rest_energy > study.rest_energy > study.variant_study("slower").rest_energy
    assert study.bed_run("faster", "small") == run.format("main")
    assert study.bed_run("slower", "small") == run.format("slower")
    assert study.bed_run("sticky", "small") == run.format("sticky")
    assert study.bed_run("sticky_necks", "small") == run.format("sticky")
    assert study.bed_run("slow_relax", "small") == run.format("slow_relax")


def test_the_calibration_interpolates_between_the_bracketing_variants():
    """p(removal) of b2 at 0.53 m/s falls from 0.3 (gamma 0.01) to 0.0 (gamma 0.05): a target of 0.1
    lies between them, at log gamma interpolated linearly (2/3 of the way: 0.01 * 5^(2/3))."""
    import pandas as pd

    def frame(p_removed):
        n = 30
        return pd.DataFrame(
            [
                {
                    "batch": "b2",
                    "member": k,
                    "v_mps": 0.53,
                    "incident_diameter_m": 52e-6,
                    "incident_kinetic_energy_J": 1e-10,
                    "incident": "stick",
                    "outcome": "stick+removal" if k <= p_removed * n else "stick",
                    "removed": int(k <= p_removed * n),
                    "loosened": 0,
                    "rebound_ratio": None,
                    "bed_kinetic_energy_end_J": 0.0,
                    "t_end_s": 5e-5,
                }
                for k in range(1, n + 1)
            ]
        )

    frames = {"a": frame(0.3), "b": frame(0.0), "main": frame(0.5)}
    cal = pf.calibrate(frames, {"a": 0.01, "b": 0.05}, "b2", 0.53, "removal", 0.1)
    assert cal["gamma_J_m2"] == pytest.approx(0.01 * 5 ** (2 / 3), rel=1e-9)
    assert [p["variant"] for p in cal["points"]] == ["a", "b"]
    assert pf.calibrate(frames, {"a": 0.01, "b": 0.05}, "b2", 0.53, "removal", 0.6)["gamma_J_m2"] is None


@pytest.mark.workflow
def test_snakemake_refuses_a_bad_fouling_section_before_any_run(tmp_path):
    """The workflow checks the fouling section when it starts: a negative speed stops it, with the
    file that sets the key and the key, and nothing is written."""
    import os
    import subprocess
    import sys

    import yaml
    from conftest import ROOT

    cfg = shipped_config()
    cfg["fouling"]["speeds"] = [0.5, -1.0]
    cfgfile = tmp_path / "config.yaml"
    cfgfile.write_text(yaml.safe_dump(cfg))
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "snakemake",
            "results/fouling/main/outcomes.csv",
            "-c1",
            "-n",
            "--snakefile",
            str(ROOT / "Snakefile"),
            "--directory",
            str(tmp_path / "work"),
            "--configfile",
            str(cfgfile),
        ],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "fouling: speeds[1] = -1.0 m/s: an impact speed must be > 0" in out
    assert f"{cfgfile} (over config/fouling.yaml): fouling: speeds[1]" in out
    assert configuration.part("fouling") == "config/fouling.yaml"
    assert configuration.part("ledger") == "config/ledger.yaml" and configuration.part("beds") == "config/config.yaml"
    assert not (tmp_path / "work" / "results").exists()
