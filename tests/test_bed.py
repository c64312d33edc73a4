"""Beds and impacts on small beds (a few layers, a few particles wide), real engine runs."""

import dataclasses
import gzip
import itertools
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from helpers import assert_overlap_is_the_geometry, assert_settled, dump, impact, settle

from liggghts_inputs.beds import Bed
from liggghts_inputs.engine.launch import compress_restarts, read_log
from liggghts_inputs.engine.provenance import sha256_file
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.runs.impact import GRAVITY, Impact, Settling, simulate_impact
from postprocess.collision import kinetic_energy
from postprocess.dump import read_dump

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def small(settings, engine, tmp_path_factory):
    """A 7x1x3 nylon bed (7 in odd layers: case 1 hits the exact middle), settled once."""
    bed = Bed(settings.materials["nylon"], settings.materials["perspex"], layers=3, width=7)
    st = Settling("gaebler", bed, settings.materials["steel"])
    root = tmp_path_factory.mktemp("small")
    summary = settle(st, root / "bed")
    return st, root, summary


@pytest.mark.parametrize(
    "law,tangential", [("gaebler", "history"), ("hertz", "kinetic_coulomb"), ("thornton_ning", "kinetic_coulomb")]
)
def test_the_settled_overlap_is_the_geometry_with_every_history(engine, settings, tmp_path, law, tangential):
    """The bed summary's largest overlap is read from the contact compute's column after the law's
    history, whose length differs from law to law (liggghts_inputs.runs.collision.history_values):
    gaebler with LIGGGHTS's sticking friction (7 values), stock hertz (3), thornton_ning (15). It
    must equal the largest overlap of the settled positions (1e-6)."""
    bed = Bed(settings.materials["nylon"], settings.materials["perspex"], layers=2, width=4)
    st = Settling(law, bed, settings.materials["steel"], tangential=tangential, t_settle=0.02, t_check=0.005)
    assert_overlap_is_the_geometry(settle(st, tmp_path / "bed"))


def test_settled_bed_is_at_rest_planar_and_elastic(small):
    """The guarantees for a settled bed (docs/outputs.md), walls included: kinetic energy below 1e-9 of a 1 m/s
    incident's; every particle-particle and particle-wall contact's largest overlap so far
    (delta_max in the law's history) under 1 % of its own pair's elastic limit delta_el (eq 4.8;
    the perspex bottom and walls, sigma_y = 76 MPa, yield before nylon), no contact yielded
    (R_c = 0 in every history); every centre still in the plane y = 0 exactly."""
    st, _, s = small
    assert_settled(st, s)
    assert s["max_abs_y_m"] == 0.0


def test_case_1_impact_is_left_right_symmetric(settings, engine, tmp_path):
    """A centre-on impact on the middle particle of a 7-wide bed: every particle's mirror image
    (x -> W - x, matched by lattice position) moves as its mirror image (v_x -> -v_x, v_z equal)
    to 1e-6 of the impact speed, 0.5 ms after impact.

    Without adhesion (gamma = 0): the thesis law's adhesion switches on in a step at first touch,
    and the settled bed's near-zero-overlap contacts keep chattering at ~1e-6 m/s, which breaks
    the symmetry at the 1e-8 m level before any impact (docs/differences.md)."""
    dry = {n: dataclasses.replace(settings.materials[n], gamma=0.0) for n in ("nylon", "perspex", "steel")}
    bed = Bed(dry["nylon"], dry["perspex"], layers=3, width=7)
    st = Settling("gaebler", bed, dry["steel"])
    settle(st, tmp_path / "bed")
    v = 2.0
    s = impact(Impact(st, 1, v, t_end=5e-4, frame_every=2.5e-4, frame_until=5e-4), tmp_path / "bed", tmp_path / "seq")
    W = bed.container_width
    assert s["start"]["x_m"] == pytest.approx(0.5 * W, abs=1e-15)
    p = bed.positions()
    mirror = {
        i + 1: int(np.argmin((p[:, 0] - (W - p[i, 0])) ** 2 + (p[:, 2] - p[i, 2]) ** 2)) + 1 for i in range(len(p))
    }
    frames = read_dump(dump(tmp_path / "seq", "dump.frames"))
    assert len(frames.steps) == 3
    f = -1
    idx = {int(k): n for n, k in enumerate(frames["id"][f])}
    x, z, vx, vz = (frames[c][f] for c in ("x", "z", "vx", "vz"))
    moved = 0.0
    for i, j in mirror.items():
        a, b = idx[i], idx[j]
        assert x[a] == pytest.approx(W - x[b], abs=1e-9 * bed.d)
        assert z[a] == pytest.approx(z[b], abs=1e-9 * bed.d)
        assert vx[a] == pytest.approx(-vx[b], abs=1e-6 * v)
        assert vz[a] == pytest.approx(vz[b], abs=1e-6 * v)
        moved = max(moved, abs(vz[a]))
    assert moved > 0.01 * v  # the bed did move: the symmetry is not that of a bed at rest
    inc = idx[max(idx)]
    assert abs(vx[inc]) < 1e-6 * v


def test_repeated_impact_gives_the_same_ratio(small):
    st, root, _ = small
    a = impact(Impact(st, 3, 3.0), root / "bed", root / "r1")
    b = impact(Impact(st, 3, 3.0), root / "bed", root / "r2")
    assert a["velocity_ratio"] is not None
    assert a["velocity_ratio"] == b["velocity_ratio"]
    assert a["contacts"] == b["contacts"]


def test_a_thinned_incident_dump_gives_the_same_summary(small):
    """The incident's dump stored thinned (Impact.keep_every: of every stretch of frames touching or
    not, the first, the last and every 7th) against every frame of every step (free_every 1): every
    change of contact state is kept, so the contacts, the separations and every velocity ratio are
    the same to the bit, from a dump a fraction of the size."""
    st, root, _ = small
    full = impact(Impact(st, 3, 3.0), root / "bed", root / "every_step")
    thin = impact(Impact(st, 3, 3.0, free_every=5, keep_every=7), root / "bed", root / "thinned")
    assert full["n_contacts"] >= 1 and full["velocity_ratio"] is not None
    for key in ("contacts", "ratios", "velocity_ratio", "last_separation_s", "t_end_s", "rebound_speed_mps"):
        assert thin[key] == full[key], key
    kept = json.loads((root / "thinned" / "run" / "run.json").read_text())["engine"]["incident_dump"]
    n_full = len(read_dump(dump(root / "every_step", "dump.incident")).steps)
    assert kept["kept"] == len(read_dump(dump(root / "thinned", "dump.incident")).steps)
    assert kept["kept"] < n_full / 5, (kept, n_full)


def test_incident_energy_goes_into_the_bed(small):
    """Incident kinetic energy in = out + bed kinetic energy + a remainder that is stored or
    dissipated, never created: 0 <= remainder <= energy in, and the rebound is slower than the impact."""
    st, root, _ = small
    s = impact(Impact(st, 2, 4.0), root / "bed", root / "energy")
    e = s["energy"]
    assert 0 < s["velocity_ratio"] < 1
    assert e["bed_kinetic_end_J"] > 0
    assert 0.0 <= e["remainder_J"] <= e["incident_in_J"]
    assert e["incident_out_J"] + e["bed_kinetic_end_J"] <= e["incident_in_J"]


def _mechanical_energy(traj, frame, pair_pp, pair_pw, width):
    """KE + m g z + Hertz elastic energy (2/5) k delta^(5/2) of every particle-particle and
    particle-wall contact, for the frictionless, adhesion-free elastic test bed."""
    x = traj.vector("x")[frame]
    m, r = traj["mass"][frame], traj["radius"][frame]
    v = traj.vector("v")[frame]
    e = float(np.sum(0.5 * m * np.sum(v * v, axis=1) + m * GRAVITY * x[:, 2]))
    for i, j in itertools.combinations(range(len(m)), 2):
        d = r[i] + r[j] - np.linalg.norm(x[i] - x[j])
        if d > 0:
            e += 0.4 * 4 / 3 * pair_pp.Estar * np.sqrt(r[i] * r[j] / (r[i] + r[j])) * d**2.5
    for i in range(len(m)):
        for d in (r[i] - x[i, 2], r[i] - x[i, 0], r[i] - (width - x[i, 0])):
            if d > 0:
                e += 0.4 * 4 / 3 * pair_pw.Estar * np.sqrt(r[i]) * d**2.5
    return e


def test_elastic_frictionless_bed_conserves_energy(settings, engine, tmp_path):
    """With mu = 0, gamma = 0 and an impact below yield (nylon on nylon at 0.5 m/s), the law is
    Hertz and conservative: kinetic + gravitational + contact elastic energy of the whole bed at
    the end equals that at the start to 1e-3 of the incident's kinetic energy (velocity Verlet
    at dt = 1 % of the contact time). The bed's kinetic energy the deck prints (the summary's) is the
    final state's to 2e-3 (the dump's velocities to 10 um/s)."""
    dry = {n: dataclasses.replace(settings.materials[n], mu=0.0, gamma=0.0) for n in ("nylon", "perspex")}
    bed = Bed(dry["nylon"], dry["perspex"], layers=3, width=7)
    st = Settling("gaebler", bed, dry["nylon"])
    settle(st, tmp_path / "bed")
    s = impact(Impact(st, 1, 0.5, final_dump=True), tmp_path / "bed", tmp_path / "imp")
    pp, pw = Pair(dry["nylon"], dry["nylon"]), Pair(dry["nylon"], dry["perspex"], wall=True)
    W = bed.container_width
    settled = read_dump(dump(tmp_path / "bed", "dump.settled"))
    inc = read_dump(dump(tmp_path / "imp", "dump.incident"))
    final = read_dump(dump(tmp_path / "imp", "dump.final"))
    bed_mask = settled["type"][0] == 1
    e_bed0 = _mechanical_energy(_subset(settled, bed_mask), 0, pp, pw, W)
    m = inc["mass"][0, 0]
    e0 = e_bed0 + 0.5 * m * 0.5**2 + m * GRAVITY * inc["z"][0, 0]
    e1 = _mechanical_energy(final, 0, pp, pw, W)
    assert abs(e1 - e0) < 1e-3 * s["incident_kinetic_energy_J"]
    assert s["energy"]["remainder_J"] is not None
    ke_final = kinetic_energy(final, 0, mask=final["type"][0] == 1)
    assert s["bed_kinetic_energy_end_J"] == pytest.approx(ke_final, rel=2e-3)


def _subset(traj, mask):
    from postprocess.dump import Trajectory

    return Trajectory(steps=traj.steps, columns={k: v[:, mask] for k, v in traj.columns.items()})


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(layers=0), "at least one layer"),
        (dict(layers=3, width=1), "at least 2 particles"),
    ],
)
def test_impossible_beds_are_rejected(settings, kwargs, message):
    with pytest.raises(InputError, match=message):
        Bed(settings.materials["nylon"], settings.materials["perspex"], **kwargs)


def test_bad_case_and_narrow_bed_are_rejected(settings):
    bed = Bed(settings.materials["nylon"], settings.materials["perspex"], layers=3, width=7)
    with pytest.raises(InputError, match="impact case 4"):
        bed.impact_point(4, settings.materials["steel"])
    narrow = Bed(settings.materials["nylon"], settings.materials["perspex"], layers=3, width=2)
    with pytest.raises(InputError, match="too narrow for impact case 2"):
        narrow.impact_point(2, settings.materials["steel_100Cr6"])  # a 20 mm sphere on a 10 mm bed
    with pytest.raises(InputError, match="unknown material 'copper'"):
        settings.impact("gaebler", "copper-42x1x9", "steel", 1, 2.0)
    with pytest.raises(InputError, match="at least one layer"):
        settings.impact("gaebler", "nylon-42x1x0", "steel", 1, 2.0)
    with pytest.raises(InputError, match="impact case 5"):
        settings.impact("gaebler", "nylon-42x1x9", "steel", 5, 2.0)


def test_settling_until_rest_ends_early_with_the_fixed_time_beds_state(settings, engine, tmp_path):
    """until_rest ends the damped stage at the first check (every rest_every) at which the bed's
    kinetic energy is below until_rest N m g d. It must end before t_settle, at a multiple of
    rest_every, with the energy below the bound then (the undamped stretch after it adds little), and
    the bed must be the one a fixed damped stage of that length gives, to the last digit (the chunks
    are one run: LIGGGHTS's later chunks skip the setup); a bound no bed reaches runs t_settle."""
    bed = Bed(settings.materials["nylon"], settings.materials["perspex"], layers=3, width=6)
    kw = dict(t_settle=0.05, t_check=0.002, damping_time=1.5e-4)
    st = Settling("gaebler", bed, settings.materials["steel"], until_rest=1e-11, rest_every=0.002, **kw)
    early = settle(st, tmp_path / "early")
    t = early["damped_s"]
    assert 0 < t < 0.05 and abs(t / 0.002 - round(t / 0.002)) < 1e-9
    assert early["valid"] and early["kinetic_energy_J"] < 1e-5 * st.weight_energy
    # a fixed stage of t: ceil(t_settle / dt) steps, so t_settle half a step short of t
    fixed = settle(dataclasses.replace(st, until_rest=0.0, t_settle=t - 0.5 * st.dt), tmp_path / "fixed")
    assert fixed["damped_s"] == pytest.approx(t, rel=1e-12)
    a, b = (read_dump(dump(tmp_path / name, "dump.settled")) for name in ("early", "fixed"))
    for col in ("x", "z", "vx", "vz"):
        assert np.array_equal(a[col][0], b[col][0]), col
    # one check earlier the bed was not yet at rest: the rule took the first check below the bound
    assert t > 0.003, "the bound must take more than one check to test this"
    st_short = dataclasses.replace(st, until_rest=0.0, t_settle=t - 0.002 - 0.5 * st.dt, t_check=1e-6)
    before = settle(st_short, tmp_path / "before")
    assert before["kinetic_energy_J"] >= 1e-11 * st.weight_energy
    never = settle(dataclasses.replace(st, until_rest=1e-30, t_settle=0.006), tmp_path / "never")
    assert never["damped_s"] == pytest.approx(0.006)


def test_until_rest_out_of_range_is_rejected(settings):
    bed = Bed(settings.materials["nylon"], settings.materials["perspex"], layers=3, width=6)
    for bad in (-1e-6, 1e-5, 1.0):
        with pytest.raises(InputError, match="until_rest"):
            Settling("gaebler", bed, settings.materials["steel"], until_rest=bad)


def test_the_settled_restart_is_kept_gzipped_and_staged_for_each_impact(small, tmp_path):
    """A settled bed keeps its restart gzipped (bed.restart.gz, the same bytes each time it is
    written: its sha256 is the impact's provenance); an impact gets it decompressed into its scratch
    directory, keeps no copy, names it in run.json["staged"], and tools/rerun.py stages it again: the
    rerun, serial and deterministic, prints what the impact printed."""
    st, root, _ = small
    bed_run = root / "bed" / "run"
    assert (bed_run / "bed.restart.gz").exists() and not (bed_run / "bed.restart").exists()
    imp = Impact(st, 1, 2.0, t_max=2e-3)
    out = simulate_impact(imp, bed_run, tmp_path / "imp" / "run")
    names = sorted(p.name for p in out.iterdir())
    assert names == ["dump.incident.gz", "log.liggghts.gz", "run.json"], names  # no final state, no restart
    record = json.loads((out / "run.json").read_text())
    assert record["staged"] == {"bed.restart": str((bed_run / "bed.restart.gz").resolve())}
    assert record["provenance"]["bed_restart_sha256"] == sha256_file(bed_run / "bed.restart.gz")
    again_gz = tmp_path / "regzip"
    again_gz.mkdir()
    (again_gz / "bed.restart").write_bytes(gzip.decompress((bed_run / "bed.restart.gz").read_bytes()))
    compress_restarts(again_gz)
    assert (again_gz / "bed.restart.gz").read_bytes() == (bed_run / "bed.restart.gz").read_bytes()
    again = tmp_path / "again"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "rerun.py"), str(out), str(again)], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (again / "impact.txt").read_text() == record["printed"]["impact.txt"]


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="OpenMPI's mpirun not installed")
def test_bed_impact_on_two_ranks_gives_the_serial_result(small, tmp_path):
    """The same case-1 impact at 3 m/s on 1 and on 2 ranks (LIGGGHTS's grid cuts the flat bed at its
    middle, x = W/2, straight through the impact: the incident, its target and their contacts sit
    on the sub-domain boundary; LIGGGHTS's own count shows atoms owned by both ranks). The two runs
    may sum a particle's contact forces in another order, so they may differ by round-off, which a
    bed's many contacts amplify over a run; the velocity ratio must agree to 1e-9 and every particle's
    final position to 1e-9 of a diameter. (Measured on this bed: bit-identical.)"""
    st, root, _ = small
    imp = Impact(st, 1, 3.0, final_dump=True)
    a = impact(imp, root / "bed", tmp_path / "serial")
    b = impact(imp, root / "bed", tmp_path / "mpi", ranks=2)
    log = read_log(tmp_path / "mpi" / "run")
    assert "2 by 1 by 1 MPI processor grid" in log and "on 2 procs" in log
    own_min = float(re.findall(r"Nlocal:\s+\S+ ave \S+ max (\S+) min", log)[-1])
    assert own_min >= 1
    assert a["start"]["x_m"] == pytest.approx(0.5 * st.bed.container_width, abs=1e-12)
    assert b["velocity_ratio"] == pytest.approx(a["velocity_ratio"], abs=1e-9)
    fa, fb = read_dump(dump(tmp_path / "serial", "dump.final")), read_dump(dump(tmp_path / "mpi", "dump.final"))
    for col in ("x", "z"):
        assert np.allclose(fa[col][-1], fb[col][-1], rtol=0, atol=1e-9 * st.bed.d)


def test_picture_sequence_as_a_paraview_time_series(small, tmp_path):
    """A sequence's frames become series.pvd + one .vtu per frame that VTK reads back: the frame times
    of the dump, every particle a vertex with its radius, velocity and type as in the dump."""
    import pyvista as pv

    from postprocess.paraview import sequence_series

    st, root, _ = small
    impact(Impact(st, 1, 2.0, t_end=5e-4, frame_every=2.5e-4, frame_until=5e-4), root / "bed", tmp_path / "seq")
    pvd = sequence_series(tmp_path / "seq" / "summary.json", tmp_path / "pv")
    frames = read_dump(dump(tmp_path / "seq", "dump.frames"))
    reader = pv.get_reader(str(pvd))
    assert reader.number_time_points == len(frames.steps) == 3
    dt = json.loads((tmp_path / "seq" / "summary.json").read_text())["dt_s"]
    assert np.allclose(reader.time_values, (frames.steps - frames.steps[0]) * dt, rtol=1e-12)
    assert reader.time_values[-1] == pytest.approx(5e-4, rel=1e-3)  # frames fall on whole steps
    reader.set_active_time_point(2)
    grid = reader.read()[0]
    assert grid.n_points == frames.n_atoms
    assert np.allclose(grid.points[:, 2], frames["z"][2])
    assert np.allclose(grid.point_data["velocity"][:, 2], frames["vz"][2])
    assert np.allclose(grid.point_data["radius"], frames["radius"][2])
    assert sorted(set(grid.point_data["type"])) == [1, 2]
