"""Beds poured at random by LIGGGHTS's own insertion (liggghts_inputs.beds.PouredBed), settled, and
impacts at chosen or random points of their surface (liggghts_inputs.beds.surface)."""

import copy
import math

import numpy as np
import pytest
from helpers import assert_settled, dump, impact, settle

from liggghts_inputs.beds import normal_classes
from liggghts_inputs.config import Settings
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.impact import START_GAP_STEPS
from postprocess.dump import read_dump

BED = "nylon-poured40-4x4-sd0.1-seed3"


@pytest.fixture(scope="module")
def poured(settings, engine, tmp_path_factory):
    st = settings.settling("gaebler", BED)
    root = tmp_path_factory.mktemp("poured")
    return st, root, settle(st, root / "bed")


def test_size_classes_stand_for_the_normal_distribution():
    """Equal number fractions, so their mean is the distribution's mean (to round-off); their
    spread is the standard deviation less what the truncation at +-2.5 sd and the classes' own
    widths take away (between 0.8 and 1 sd for 7 classes)."""
    d = normal_classes(29e-6, 3.3e-6, 7)
    assert np.mean(d) == pytest.approx(29e-6, rel=1e-12)
    assert 0.8 * 3.3e-6 < np.std(d) < 3.3e-6
    assert normal_classes(1.0, 0.0, 7) == [1.0]


def test_poured_bed_settles_with_the_guarantees(poured):
    """Every particle inserted and at rest (kinetic energy below 1e-9 of a 1 m/s incident's), no
    contact yielded, particle-particle and particle-wall alike: the pour runs with the elastic stock
    hertz law, so nothing can yield while the particles fall; the thesis law then takes every
    contact on its virgin curve at rest. The largest overlap so far stays below 5 % of the elastic
    limit (measured on this bed: 0.75 %; a lattice bed's is below 1 %)."""
    st, root, s = poured
    assert s["particles"] == 40 and s["contacts"] > 40
    assert_settled(st, s, history_fraction=0.05)


def test_poured_bed_has_the_size_distribution_and_stays_in_its_container(poured):
    st, root, _ = poured
    tr = read_dump(dump(root / "bed", "dump.settled"))
    bed = tr["type"][0] == 1
    d = 2 * tr["radius"][0][bed]
    classes = st.bed.diameters()
    assert np.all(np.min(np.abs(d[:, None] - np.array(classes)[None, :]), axis=1) < 1e-12)
    assert len(set(np.round(d, 12))) >= 4  # a spread of sizes, not one
    xlo, xhi, ylo, yhi = st.bed.box()
    r = d / 2
    x, y, z = (tr[c][0][bed] for c in ("x", "y", "z"))
    assert np.all(x - r > xlo - 1e-3 * r) and np.all(x + r < xhi + 1e-3 * r)
    assert np.all(y - r > ylo - 1e-3 * r) and np.all(y + r < yhi + 1e-3 * r)
    assert np.all(z - r > -1e-3 * r)


def test_the_same_seed_pours_the_same_bed(settings, poured, tmp_path):
    """A seed fixes the pour: the same name settles into the same bed, bit for bit; another seed
    into another one."""
    _, root, _ = poured
    again = settle(settings.settling("gaebler", BED), tmp_path / "again")
    a = read_dump(dump(root / "bed", "dump.settled"))
    b = read_dump(dump(tmp_path / "again", "dump.settled"))
    assert np.array_equal(a["x"], b["x"]) and np.array_equal(a["z"], b["z"])
    assert again["kinetic_energy_J"] == poured[2]["kinetic_energy_J"]
    other = settings.bed(BED.replace("seed3", "seed4"))
    assert other.seeds() != settings.bed(BED).seeds()


@pytest.mark.parametrize("case", [0, 2])
def test_impact_on_a_poured_surface(settings, poured, tmp_path, case):
    """Over the middle (0) or a random point (k >= 1): the incident starts START_GAP_STEPS steps of
    approach above the height where it first touches the surface, the touched particle lies under it
    (horizontal distance below the two radii), the local impact angle is recorded, and the run ends
    with the incident free (it may leave upwards, or, at a glancing angle into a hollow, not at all)."""
    st, root, _ = poured
    imp = settings.impact("gaebler", BED, "steel", case, 2.0)
    s = impact(imp, root / "bed", tmp_path / f"imp{case}")
    t = s["first_touch"]
    assert 0.0 < t["alpha_deg"] <= 90.0 and s["local_impact_angle_deg"] == t["alpha_deg"]
    assert s["start"]["z_m"] == pytest.approx(t["z"] + START_GAP_STEPS * imp.dt * imp.v, rel=1e-12)
    tr = read_dump(dump(root / "bed", "dump.settled"))
    k = int(np.nonzero(tr["id"][0] == t["atom_id"])[0][0])
    sxy = math.hypot(tr["x"][0][k] - t["x"], tr["y"][0][k] - t["y"])
    assert sxy < tr["radius"][0][k] + imp.projectile.radius
    assert s["n_contacts"] >= 1 and s["rebound_resolved"] and -1.0 < s["velocity_ratio"] < 1.0


@pytest.mark.parametrize(
    "label,message",
    [
        ("nylon-poured100000-4x4", "do not fit"),
        ("nylon-poured40-4x4-sd0.5", "relative standard deviation"),
        ("nylon-poured40-8x1-gap1.1-sd0.1", "is not <material>"),
        ("nylon-poured40-8x1-sd0.1-gap1.1", "at least 1.25 particle diameters apart"),
        ("nylon-poured40-8x1", "depth of at least 2"),
        ("nylon-poured40-4x2-gap1.5", "depth must be 1"),
        ("nylon-poured0-4x4", "at least one particle"),
    ],
)
def test_a_poured_bed_that_cannot_be_built_is_rejected(settings, label, message):
    with pytest.raises(InputError, match=message):
        settings.bed(label)


def test_a_chosen_impact_point(settings):
    """Config impacts.points gives case k of a poured bed a chosen point (fractions of the container's
    width and depth); a case not named there keeps its random point; a chosen point where the
    incident would touch a side wall, or outside [0, 1], is rejected before any run."""
    cfg = copy.deepcopy(settings.cfg)
    cfg["impacts"]["points"] = {7: [0.25, 0.75]}
    s = Settings(cfg)
    imp = s.impact("gaebler", BED, "steel", 7, 2.0)
    xlo, xhi, ylo, yhi = imp.settling.bed.box()
    assert imp.start()[:2] == pytest.approx((xlo + 0.25 * (xhi - xlo), ylo + 0.75 * (yhi - ylo)), abs=1e-15)
    assert (
        s.impact("gaebler", BED, "steel", 6, 2.0).start()[:2]
        == settings.impact("gaebler", BED, "steel", 6, 2.0).start()[:2]
    )
    for bad, message in (([0.01, 0.5], "would touch a side wall"), ([1.5, 0.5], "each in \\[0, 1\\]")):
        cfg["impacts"]["points"] = {7: bad}
        with pytest.raises(InputError, match=message):
            Settings(cfg).impact("gaebler", BED, "steel", 7, 2.0)


def test_bad_impact_points_on_a_poured_bed(settings):
    with pytest.raises(InputError, match="larger than the container"):
        settings.impact("gaebler", "nylon-poured10-2x2", "steel_100Cr6", 0, 2.0)
    with pytest.raises(InputError, match="speed"):
        settings.impact("gaebler", BED, "steel", 0, 0.0)
