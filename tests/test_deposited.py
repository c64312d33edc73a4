"""Beds grown by deposition (liggghts_inputs/beds/deposited.py): the hit-and-stick growth against the
known structure of ballistic deposits, its bad input, and a small deposited bronze bed settled by the
real engine under the thesis law, held by its adhesion."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from helpers import settle
from test_fouling import small_config

from liggghts_inputs.beds.deposited import _grow
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.studies import fouling
from postprocess import fouling as pf


def _overlaps(g: np.ndarray, lx: float, ly: float) -> np.ndarray:
    """Every pair's overlap (positive: touching) in the periodic cell; the diagonal -1."""
    d = g[:, None, :3] - g[None, :, :3]
    d[..., 0] -= lx * np.round(d[..., 0] / lx)
    d[..., 1] -= ly * np.round(d[..., 1] / ly)
    ov = 0.5 * (g[:, None, 3] + g[None, :, 3]) - np.sqrt((d**2).sum(-1))
    np.fill_diagonal(ov, -1.0)
    return ov


def test_every_particle_sticks_where_it_first_touches():
    """Hit and stick: no two particles overlap by more than the stated overlap, and each particle
    touches the plate or a particle that arrived before it at exactly that overlap (to 1e-9 of it),
    below its centre (it came from above)."""
    eps, n, w = 1.0e-5, 400, 6.0
    g = _grow(n, (0.9, 1.0, 1.1), (0.0, w, 0.0, w), eps, 7)
    ov = _overlaps(g, w, w)
    assert ov.max() <= eps * (1 + 1e-9)
    for i in range(n):
        on_plate = abs(g[i, 2] - (0.5 * g[i, 3] - eps)) <= 1e-9 * eps
        below = [j for j in range(i) if abs(ov[i, j] - eps) <= 1e-9 * eps and g[j, 2] < g[i, 2]]
        assert on_plate or below, i


def test_a_monodisperse_deposit_has_the_ballistic_structure():
    """Ballistic deposition of equal spheres along vertical paths (Lubachevsky, Privman and Roy 1992,
    cond-mat/9207014): a sparse deposit, its bulk space-filling fraction about 15 % and about two
    contacts a sphere. Here 6 000 spheres in a periodic cell 20 diameters wide, between 10 and 40
    diameters up: solid fraction within 0.135-0.165, contacts a sphere within 1.8-2.2."""
    w = 20.0
    g = _grow(6000, (1.0,), (0.0, w, 0.0, w), 1.0e-9, 3)
    z = g[:, 2]
    bulk = (z >= 10.0) & (z < 40.0)
    phi = bulk.sum() * math.pi / 6.0 / (w * w * 30.0)
    assert 0.135 <= phi <= 0.165, phi
    contacts = (_overlaps(g, w, w) > 0).sum(axis=1)
    assert 1.8 <= contacts[bulk].mean() <= 2.2, contacts[bulk].mean()


def test_the_same_seed_grows_the_same_bed_and_another_seed_another():
    a = _grow(50, (1.0,), (0.0, 4.0, 0.0, 4.0), 1.0e-5, 1)
    b = _grow(50, (1.0,), (0.0, 4.0, 0.0, 4.0), 1.0e-5, 1)
    c = _grow(50, (1.0,), (0.0, 4.0, 0.0, 4.0), 1.0e-5, 2)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


@pytest.mark.parametrize(
    "bed, message",
    [
        ({"particles": 100, "width": 5, "deposited": True, "seed": -1}, "seed = -1"),
        ({"particles": 100, "width": 1, "deposited": True}, "width = 1"),
    ],
)
def test_a_deposited_bed_that_cannot_be_grown_is_refused(bed, message):
    cfg = small_config(beds={"dep": bed}, bed="dep")
    with pytest.raises(InputError, match=message):
        fouling.Study(cfg)


def test_a_deposited_bed_outside_a_periodic_cell_or_with_a_bad_overlap_is_refused():
    study = fouling.Study(small_config(beds={"dep": {"particles": 100, "width": 5, "deposited": True}}, bed="dep"))
    bed = study.bed("dep")
    with pytest.raises(InputError, match="periodic cell"):
        dataclasses.replace(bed, container="walls")
    with pytest.raises(InputError, match="overlap = 0.01"):
        dataclasses.replace(bed, overlap=0.01)


def test_a_deposited_bed_settles_held_by_its_adhesion(engine, tmp_path):
    """The thesis law settles a small deposited bronze bed (100 particles, a 5 x 5 diameter cell) under
    gravity: it is valid (every particle there, at rest), no contact yielded, every particle still on
    the plate's cluster (adhesion holds the chains: 1e3 times a particle's weight), and its solid
    fraction (postprocess/fouling.py's bulk measure, 2 d from the plate and the top) stays the
    deposit's as built to 1 %: the contacts close only from the placement's 1e-5 d to the law's
    equilibrium overlap, and nothing rearranges."""
    study = fouling.Study(small_config(beds={"dep": {"particles": 100, "width": 5, "deposited": True}}, bed="dep"))
    st = study.settling("dep")
    assert st.bed.label.startswith("bronze-deposited100-5x5") and st.bed.stacking == "deposited"
    assert "deposition" in st.parameters() and st.parameters()["pour"] is None
    s = settle(st, tmp_path / "bed")
    assert s["valid"] and s["particles"] == 100, s
    assert s["yielded_contacts"] == 0
    s = pf.add_connectivity(tmp_path / "bed" / "summary.json", st.bed.period(), st.bed.d, run_dir=Path(s["run_dir"]))
    assert s["connected_fraction"] == 1.0
    g = st.bed.grown()
    xlo, xhi, ylo, yhi = st.bed.box()
    built = pf.bulk_solid_fraction(g[:, 2], 0.5 * g[:, 3], (xhi - xlo) * (yhi - ylo), 2.0 * st.bed.d)
    assert s["solid_fraction"] == pytest.approx(built, rel=0.01)
