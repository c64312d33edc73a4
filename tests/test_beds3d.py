"""Beds of any depth and their containers (liggghts_inputs.beds): the lattices' geometry, the naming
scheme of result paths, the containers' walls, and real settling and impact runs on them."""

import shutil

import numpy as np
import pytest
from helpers import assert_settled, dump, impact, settle

from liggghts_inputs.engine.launch import read_log
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.impact import Impact, Settling
from postprocess.dump import read_dump


def _pair_distances(p: np.ndarray, period: tuple[float, float] | None = None) -> np.ndarray:
    """All centre-to-centre distances (minimum image in x and y if periodic)."""
    diff = p[:, None, :] - p[None, :, :]
    if period is not None:
        for k, length in enumerate(period):
            if length:
                diff[..., k] -= length * np.round(diff[..., k] / length)
    dist = np.linalg.norm(diff, axis=-1)
    return dist[np.triu_indices(len(p), 1)]


@pytest.mark.parametrize(
    "label,neighbours", [("nylon-6x6x4", 12), ("nylon-6x6x4-rect", 6), ("nylon-6x6x4-periodic", 12)]
)
def test_lattices_touch_without_overlap(settings, label, neighbours):
    """Hexagonal close packing (and simple cubic with -rect): no two spheres closer than d, every
    particle of the lattice's interior touching 12 (6) neighbours at exactly d, the layers
    d sqrt(2/3) (d) apart; every sphere inside its container, the outermost ones touching the walls."""
    bed = settings.bed(label)
    d = bed.d
    p = bed.positions()
    assert len(p) == bed.n_particles == 6 * 6 * 4
    xlo, xhi, ylo, yhi = bed.box()
    period = (xhi - xlo, yhi - ylo) if bed.container == "periodic" else None
    dist = _pair_distances(p, period)
    assert dist.min() == pytest.approx(d, rel=1e-12)
    touching = np.isclose(_pair_distances(p, period), d, rtol=1e-9)
    full = np.zeros((len(p), len(p)), bool)
    full[np.triu_indices(len(p), 1)] = touching
    full = full | full.T
    count = full.sum(axis=1)
    if period is not None:  # every particle of a periodic layer is interior in x and y
        mid = (p[:, 2] > p[:, 2].min() + 1e-9) & (p[:, 2] < p[:, 2].max() - 1e-9)
    else:
        margin = 1.01 * d
        mid = (
            (p[:, 0] > xlo + margin)
            & (p[:, 0] < xhi - margin)
            & (p[:, 1] > ylo + margin)
            & (p[:, 1] < yhi - margin)
            & (p[:, 2] > p[:, 2].min() + 1e-9)
            & (p[:, 2] < p[:, 2].max() - 1e-9)
        )
    assert mid.any() and np.all(count[mid] == neighbours)
    r = np.full(len(p), 0.5 * d)
    for w in bed.walls():
        ov = w.overlap(p, r)
        assert ov.max() == pytest.approx(0.0, abs=1e-12 * d), w.name  # touching, never into the wall
    layers = np.unique(np.round(p[:, 2] / d, 9))
    assert np.allclose(np.diff(layers) * d, bed.layer_spacing)


@pytest.mark.parametrize(
    "label",
    [
        "nylon-42x1x9",
        "steel_100Cr6-5x1x3-rect",
        "nylon-42x1x9-on-bottom_E1e6",
        "nylon-12x12x6",
        "nylon-8x8x4-rect-periodic",
        "nylon-42x1x9-gap1.1",
        "nylon-16x16x6-periodic-on-bottom_E1e8",
    ],
)
def test_one_naming_scheme(settings, label):
    """Every bed's name in a result path builds the bed that gives back the same name."""
    assert settings.bed(label).label == label


@pytest.mark.parametrize(
    "label,message",
    [
        ("nylon-12x12", "is not <material>-<width>x<depth>x<layers>"),
        ("nylon-12x12x6-hex", "is not <material>"),
        ("nylon-4x4x0", "at least one layer"),
        ("nylon-4x0x3", "at least one row"),
        ("nylon-5x5x3-periodic", "even depth"),
        ("nylon-6x2x3-gap1.5", "depth must be 1"),
        ("nylon-42x1x9-gap0.9", "at least 1 particle diameters apart"),
        ("copper-4x4x3", "unknown material 'copper'"),
    ],
)
def test_a_bed_that_cannot_be_built_is_rejected_by_name(settings, label, message):
    with pytest.raises(InputError, match=message):
        settings.bed(label)


def test_processor_grids(settings):
    """A planar bed is cut along x; a deep one into columns, the longer side first; more ranks than
    columns is an error before any run, and so is zero."""
    assert settings.bed("nylon-42x1x9").processor_grid(2) == (2, 1, 1)
    assert settings.bed("nylon-12x12x6").processor_grid(2) == (2, 1, 1)
    assert settings.bed("nylon-12x12x6").processor_grid(4) == (2, 2, 1)
    assert settings.bed("nylon-4x16x6").processor_grid(2) == (1, 2, 1)
    with pytest.raises(InputError, match="cannot be cut into 7 sub-domains"):
        settings.bed("nylon-2x3x3").processor_grid(7)
    with pytest.raises(InputError, match="integer >= 1"):
        settings.bed("nylon-12x12x6").processor_grid(0)


@pytest.fixture(scope="module")
def deep(settings, engine, tmp_path_factory):
    """A 5x4x3 close-packed nylon bed in a perspex box, settled once (60 particles)."""
    st = Settling("gaebler", settings.bed("nylon-5x4x3"), settings.materials["steel"])
    root = tmp_path_factory.mktemp("deep")
    return st, root, settle(st, root / "bed")


def test_deep_bed_settles_at_rest_and_elastic(deep):
    st, _, s = deep
    assert_settled(st, s)
    assert len(s["parameters"]["deck_variables"]) and s["parameters"]["container"] == "walls"


@pytest.mark.parametrize("label", ["nylon-4x4x3-periodic", "nylon-7x1x3-gap1.1"])
def test_periodic_and_quasi_2d_beds_settle(engine, settings, tmp_path, label):
    """A periodic layer (no side walls) and the experiment's quasi-2D container (front and back
    walls 1.1 d apart) settle with the same guarantees; in the gap the particles may leave the
    plane y = 0, and they stay between the walls."""
    st = Settling("gaebler", settings.bed(label), settings.materials["steel"])
    s = settle(st, tmp_path / "bed")
    assert_settled(st, s)
    if st.bed.container == "gap":
        y = read_dump(dump(tmp_path / "bed", "dump.settled"))["y"][0]
        _, _, ylo, yhi = st.bed.box()
        assert np.all(y - 0.5 * st.bed.d >= ylo - 1e-9) and np.all(y + 0.5 * st.bed.d <= yhi + 1e-9)


def test_impact_on_a_deep_bed(deep, tmp_path):
    """Case 1 on the top-layer particle nearest the middle: the incident comes down on it at
    (x_t, y_t), touches the bed, and rebounds (a steel sphere on nylon at 3 m/s)."""
    st, root, _ = deep
    s = impact(Impact(st, 1, 3.0), root / "bed", tmp_path / "imp")
    xt, yt, _ = st.bed.target()
    assert (s["start"]["x_m"], s["start"]["y_m"]) == pytest.approx((xt, yt), abs=1e-12)
    assert s["n_contacts"] >= 1 and s["rebound_resolved"]
    assert 0.0 < s["velocity_ratio"] < 1.0


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="OpenMPI's mpirun not installed")
def test_deep_bed_impact_on_two_ranks_gives_the_serial_result(deep, tmp_path):
    """The same impact on 1 and 2 ranks (the box cut at x = W/2, through the target column: its
    contacts cross the sub-domain boundary): the velocity ratio agrees to 1e-9, every final
    position to 1e-9 d (different summation orders may round differently)."""
    st, root, _ = deep
    imp = Impact(st, 1, 3.0, final_dump=True)
    a = impact(imp, root / "bed", tmp_path / "serial")
    b = impact(imp, root / "bed", tmp_path / "mpi", ranks=2)
    log = read_log(tmp_path / "mpi" / "run")
    assert "2 by 1 by 1 MPI processor grid" in log
    assert b["velocity_ratio"] == pytest.approx(a["velocity_ratio"], abs=1e-9)
    fa, fb = read_dump(dump(tmp_path / "serial", "dump.final")), read_dump(dump(tmp_path / "mpi", "dump.final"))
    for col in ("x", "y", "z"):
        assert np.allclose(fa[col][-1], fb[col][-1], rtol=0, atol=1e-9 * st.bed.d)
