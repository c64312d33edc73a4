"""The decks run by hand with their defaults, with either law, and under MPI."""
import shutil
import subprocess

import numpy as np
import pytest

from postprocess.dump import read_dump
from postprocess.engine import DECKS


def _liggghts(engine, deck, out, *var, mpi=0):
    cmd = [str(engine), "-in", deck, "-echo", "none", "-screen", "none", "-log", str(out / "log"),
           "-var", "out", str(out)]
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


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="OpenMPI's mpirun not installed")
def test_two_processes_give_the_serial_result(engine, tmp_path):
    """mpirun -np 2 splits the box between the spheres (ghost-atom contact); the final state must
    equal the serial run's to 1e-10 relative."""
    (tmp_path / "s").mkdir()
    (tmp_path / "p").mkdir()
    serial = _liggghts(engine, "in.two_spheres", tmp_path / "s", ("v", 5))
    par = _liggghts(engine, "in.two_spheres", tmp_path / "p", ("v", 5), mpi=2)
    assert "2 procs" in (par / "log").read_text()
    a, b = read_dump(serial / "dump.collision"), read_dump(par / "dump.collision")
    for col in ("x", "vx", "fx"):
        assert np.allclose(a[col][-1], b[col][-1], rtol=1e-10, atol=1e-14)


def test_bed_decks_run_by_hand_with_defaults(settings, engine, tmp_path):
    """in.bed_settle's default bed include is what the builder writes for nylon-42x1x9, and the
    two bed decks run by hand: settle (shortened), then an impact on the written restart."""
    assert (DECKS / "beds" / "nylon-42x1x9.in").read_text() == \
        settings.bed("nylon-42x1x9").create_atoms_include()
    _liggghts(engine, "in.bed_settle", tmp_path, ("t_settle", 0.002), ("t_check", 0.001))
    _liggghts(engine, "in.bed_impact", tmp_path, ("restart", tmp_path / "bed.restart"))
    assert "touched_ever 1" in (tmp_path / "impact.txt").read_text()
