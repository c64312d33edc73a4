"""A sintered neck (thesis 3.1.4) in the thesis law, run by the real engine against its closed form.

Model gaebler's neck (custom_contact/src/normal_model_gaebler.h, header comment) is a contact that
starts yielded with the neck's contact radius a_n = (X/D) 2 R*: the unloading curve of eqs 4.15-4.16
for delta_max = a_n^2 / R*, shifted to rest where it forms, holding on past the geometric contact until
it breaks at the tension F_adh = 1.5 pi R_c Gamma (eq 4.17 with the neck's R_c).
:func:`liggghts_inputs.physics.theory.neck_state` is the closed form; each test states its tolerance.
"""

import math
import re
import shutil

import numpy as np
import pytest
from helpers import run
from test_decks import _liggghts
from test_fouling import small_config

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.runs.collision import Collision, check_neck_ratio
from liggghts_inputs.studies import fouling
from postprocess.dump import read_dump

RATIO = 0.24  # X/D of the thesis's sintered bed
DELTA_0 = 1.0e-9  # the geometric overlap the neck forms at [m]


@pytest.fixture(scope="module")
def bronze_pair():
    """Two 52 um bronze spheres (batch 2 of the thesis) with the calibrated surface energy."""
    study = fouling.Study(small_config(0.027))
    return Pair(study.incident(52e-6), study.incident(52e-6))


def _neck_run(pair, dest, pull_fraction_per_period, periods):
    ns = theory.neck_state(pair, RATIO, DELTA_0)
    period = 2 * math.pi / math.sqrt(ns["stiffness"] / pair.mstar)
    rate = pull_fraction_per_period * ns["F_adh"] / period
    col = Collision(
        "gaebler", pair, 0.0, gap=-DELTA_0, dt_override=period / 200, tend=periods * period, pull_rate=rate, neck=RATIO
    )
    run(col, dest)
    series = np.loadtxt(dest / "timeseries.csv.gz", delimiter=",", skiprows=1)
    return ns, rate, series


def test_a_neck_is_at_rest_where_it_forms(bronze_pair, engine, tmp_path):
    """With no pull, the pair joined by a neck stays where the neck formed: the normal force stays
    below 1e-6 F_adh and the overlap within 1e-6 of delta_r of DELTA_0 over 20 oscillation periods
    (a neck formed off its rest point would oscillate with an amplitude of order delta_r)."""
    ns, _, ts = _neck_run(bronze_pair, tmp_path / "rest", 0.0, 20)
    assert np.max(np.abs(ts[:, 2])) < 1e-6 * ns["F_adh"]
    assert np.max(np.abs(ts[:, 1] - DELTA_0)) < 1e-6 * ns["delta_r"]


def test_a_pulled_neck_follows_its_closed_form_and_breaks_at_F_adh(bronze_pair, engine, tmp_path):
    """A slowly growing pull (F_adh over 20 periods): while it holds, the normal force is the shifted
    unloading curve k(R_c) (delta + offset - delta_p)^1.5 - F_adh (1e-6 of F_adh), past the geometric
    contact too; the largest tension is F_adh = 1.5 pi R_c Gamma (1e-4; 30 times a powder contact's);
    the stiffness at rest is 2 E* a_r (2 %, a secant over the first 2 % of F_adh); it breaks at the
    geometric overlap DELTA_0 - delta_r (1e-3 of delta_r) and carries no force after."""
    p = bronze_pair
    ns, rate, ts = _neck_run(p, tmp_path / "pull", 1 / 20, 30)
    d, F = ts[:, 1], ts[:, 2]
    held = np.nonzero(F < -1e-9 * ns["F_adh"])[0]
    i_break = held[-1]
    assert np.all(np.abs(F[i_break + 1 :]) < 1e-12 * ns["F_adh"])
    on = np.arange(len(F)) <= i_break
    curve = theory.hertz_k(p, ns["R_c"]) * np.clip(d[on] + ns["offset"] - ns["delta_p"], 0, None) ** 1.5 - ns["F_adh"]
    assert np.max(np.abs(F[on] - curve)) < 1e-6 * ns["F_adh"]
    assert d[i_break] < 0 and d[i_break] == pytest.approx(ns["delta_break"], abs=1e-3 * ns["delta_r"])
    assert -F.min() == pytest.approx(ns["F_adh"], rel=1e-4)
    assert ns["F_adh"] == pytest.approx(1.5 * math.pi * ns["R_c"] * p.Gamma, rel=1e-12)
    assert ns["F_adh"] > 30 * theory.adhesion_force(p)
    small = on & (F < -1e-9 * ns["F_adh"]) & (F > -0.02 * ns["F_adh"])
    secant = np.polyfit(d[small], F[small], 1)[0]
    assert secant == pytest.approx(ns["stiffness"], rel=2e-2)
    # the pull's own ramp lags by less than a period behind the force the neck breaks at
    assert ts[i_break, 0] * rate == pytest.approx(ns["F_adh"], rel=0.1)


@pytest.mark.parametrize("ratio", [0.0, 1.0, -0.1, 1.5, "0.24", True])
def test_a_neck_ratio_outside_zero_one_is_refused(ratio, bronze_pair):
    """X/D must lie in (0, 1): refused with a message naming the ratio, before any run."""
    with pytest.raises(InputError, match="neck ratio X/D"):
        check_neck_ratio(ratio, "test")
    if isinstance(ratio, float) and ratio:
        with pytest.raises(InputError, match="neck ratio X/D"):
            Collision("gaebler", bronze_pair, 0.0, gap=-DELTA_0, dt_override=1e-9, tend=1e-8, neck=ratio)


def test_a_neck_needs_the_thesis_law_between_spheres(bronze_pair):
    with pytest.raises(InputError, match="needs the thesis law"):
        Collision("hertz", bronze_pair, 0.0, gap=-DELTA_0, dt_override=1e-9, tend=1e-8, neck=RATIO)


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="OpenMPI's mpirun not installed")
def test_a_neck_across_two_ranks_is_the_serial_one(settings, engine, tmp_path):
    """A neck whose two spheres lie on two MPI ranks (`processors 2 1 1` cuts the box at x = 0,
    `shift` puts the contact there): each rank sees the other's sphere as a ghost, whose neckRatio
    must be communicated (ghosts of periodic images need the same). The pulled neck's trajectory
    equals the serial run's to 1e-10 and breaks at the same F_adh (1e-3)."""
    p = settings.pair("steel-nylon")  # in.two_spheres's default materials: steel (1) and nylon (2)
    ns = theory.neck_state(p, RATIO, 1e-7)
    period = 2 * math.pi / math.sqrt(ns["stiffness"] / p.mstar)
    var = [
        ("v", 0.0),
        ("gap", -1e-7),
        ("neck", RATIO),
        ("dt", period / 200),
        ("tend", 30 * period),
        ("pull_rate", ns["F_adh"] / (20 * period)),
        ("dump_every", 20),
        ("shift", p.b.d / 2),
    ]
    for d in ("s", "p"):
        (tmp_path / d).mkdir()
    serial = _liggghts(engine, "in.two_spheres", tmp_path / "s", *var)
    par = _liggghts(engine, "in.two_spheres", tmp_path / "p", *var, ("px", 2), ("py", 1), ("pz", 1), mpi=2)
    assert "2 by 1 by 1 MPI processor grid" in (par / "log").read_text()
    a, b = read_dump(serial / "dump.collision"), read_dump(par / "dump.collision")
    assert a["x"][:, 0].max() < 0 < a["x"][:, 1].min()
    for col in ("x", "vx", "fx"):
        assert np.allclose(a[col], b[col], rtol=1e-10, atol=1e-10 * np.abs(a[col]).max())
    t = a.steps * period / 200
    tension = -(a["fx"][:, 1] - ns["F_adh"] / (20 * period) * t)  # the contact's pull on sphere 2
    assert tension.max() == pytest.approx(ns["F_adh"], rel=1e-3)


def test_the_python_neck_reach_is_the_engines():
    """liggghts_inputs.physics.theory.NECK_REACH (the bad-input check and the closed form) mirrors the law's
    Gaebler::NECK_REACH (how far past touching the engine computes a neck): they must agree."""
    from conftest import ROOT

    header = (ROOT / "custom_contact" / "src" / "normal_model_gaebler.h").read_text()
    m = re.search(r"static const double NECK_REACH = ([0-9.eE+-]+);", header)
    assert m and float(m.group(1)) == theory.NECK_REACH
