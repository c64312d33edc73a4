"""The decks run by hand with their defaults, with either law, and under MPI."""

import re
import shutil
import subprocess

import numpy as np
import pytest

from liggghts_inputs.engine.launch import DECKS
from postprocess.dump import read_dump


def _liggghts(engine, deck, out, *var, mpi=0):
    cmd = [
        str(engine),
        "-in",
        deck,
        "-echo",
        "none",
        "-screen",
        "none",
        "-log",
        str(out / "log"),
        "-var",
        "out",
        str(out),
    ]
    for k, v in var:
        cmd += ["-var", k, str(v)]
    if mpi:
        cmd = [shutil.which("mpirun"), "--allow-run-as-root", "--oversubscribe", "-np", str(mpi)] + cmd
    subprocess.run(cmd, cwd=DECKS, check=True, capture_output=True, timeout=120)
    return out


@pytest.mark.parametrize("law", ["gaebler", "hertz"])
@pytest.mark.parametrize("deck", ["in.two_spheres", "in.sphere_wall"])
def test_deck_runs_by_hand_with_defaults(engine, tmp_path, deck, law):
    out = _liggghts(engine, deck, tmp_path, ("law", law))
    tr = read_dump(out / "dump.collision")
    assert len(tr.steps) > 100
    # the bodies came apart again: the relative normal velocity changed sign
    vel = tr["vx"][:, 0] - tr["vx"][:, 1] if deck == "in.two_spheres" else tr["vz"][:, 0]
    assert np.sign(vel[0]) != np.sign(vel[-1])


def test_bench_deck_runs(engine, tmp_path):
    out = _liggghts(engine, "in.bench_stack", tmp_path, ("nsteps", 200))
    assert "Loop time of" in (out / "log").read_text()


def _nlocal_nghost(log: str):
    """LIGGGHTS's own per-process counts after a run: (min, max) of owned atoms and of ghosts."""
    own = re.search(r"Nlocal:\s+\S+ ave (\S+) max (\S+) min", log)
    ghost = re.search(r"Nghost:\s+\S+ ave (\S+) max (\S+) min", log)
    return (float(own.group(2)), float(own.group(1))), (float(ghost.group(2)), float(ghost.group(1)))


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="OpenMPI's mpirun not installed")
def test_two_processes_give_the_serial_result(engine, tmp_path):
    """A contact across the sub-domain boundary: `processors 2 1 1` cuts the box at x = 0 and the
    spheres are shifted so that they touch there, one on each side. LIGGGHTS's own counts show each
    process owning one sphere and holding the other as a ghost, so the contact force is computed
    from ghost atoms. The trajectory must equal the serial run's to 1e-10 relative: the same
    pair force, evaluated on both sides with the same history (newton off), summed in one term."""
    (tmp_path / "s").mkdir()
    (tmp_path / "p").mkdir()
    var = [("v", 5), ("shift", 2.5e-3), ("px", 2), ("py", 1), ("pz", 1)]
    serial = _liggghts(engine, "in.two_spheres", tmp_path / "s", *var[:2])
    par = _liggghts(engine, "in.two_spheres", tmp_path / "p", *var, mpi=2)
    log = (par / "log").read_text()
    assert "2 by 1 by 1 MPI processor grid" in log and "2 procs" in log
    (own_min, own_max), (ghost_min, _) = _nlocal_nghost(log)
    assert own_min == own_max == 1 and ghost_min >= 1
    a, b = read_dump(serial / "dump.collision"), read_dump(par / "dump.collision")
    assert a["x"][:, 0].max() < 0 < a["x"][:, 1].min()  # one sphere on each side, all along
    assert np.abs(a["fx"][:, 0]).max() > 0  # they did touch
    for col in ("x", "vx", "fx"):
        assert np.allclose(a[col], b[col], rtol=1e-10, atol=1e-10 * np.abs(a[col]).max())


def test_bed_decks_run_by_hand_with_defaults(settings, engine, tmp_path):
    """in.bed_settle's default includes (the bed, its container's walls, the thesis law's wall
    histories) are what the builder writes for nylon-42x1x9, and the two bed decks run by hand:
    settle (shortened), then an impact on the written restart."""
    bed = settings.bed("nylon-42x1x9")
    assert (DECKS / "beds" / "nylon-42x1x9.in").read_text() == bed.create_atoms_include()
    assert (DECKS / "beds" / "nylon-42x1x9-container.in").read_text() == bed.container_include()
    assert (DECKS / "beds" / "nylon-42x1x9-wall_dump.in").read_text() == bed.wall_history_dump()
    _liggghts(engine, "in.bed_settle", tmp_path, ("t_settle", 0.002), ("t_check", 0.001))
    _liggghts(engine, "in.bed_impact", tmp_path, ("restart", tmp_path / "bed.restart"))
    assert "touched_ever 1" in (tmp_path / "impact.txt").read_text()
