"""Launching the engine: no singleton daemon, bounded retries of launches that fail outside the run,
no retry of runs that fail for their own reason, and nothing left behind by a killed run."""

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import shipped_config

from liggghts_inputs.engine.launch import LAUNCH_ATTEMPTS, EngineFailure, engine_env, read_log, run_deck
from liggghts_inputs.engine.scratch import sweep as sweep_scratch

ROOT = Path(__file__).resolve().parent.parent
SHORT = {"law": "gaebler", "v": "1.0", "tend": "1e-6"}


def test_serial_run_starts_no_daemon(engine, tmp_path):
    """A serial run is an isolated singleton: it finishes in one attempt and its log shows LIGGGHTS ran
    on one process; OpenMPI's singleton daemon (orted) is never forked (the environment says so)."""
    out = run_deck("in.two_spheres", SHORT, {}, tmp_path / "run")
    launch = json.loads((out / "run.json").read_text())["launch"]
    assert launch.pop("wall_s") > 0
    assert launch == {"ranks": 1, "attempts": 1, "failed_launches": []}
    env = engine_env(1, session_base=tmp_path)
    assert env["OMPI_MCA_orte_tmpdir_base"] == str(tmp_path)  # a session directory of its own
    assert "on 1 procs" in read_log(out)
    assert engine_env(1)["OMPI_MCA_ess_singleton_isolated"] == "1"


def test_a_finished_run_keeps_its_inputs_in_its_record_and_runs_again_by_hand(engine, tmp_path):
    """A finished run keeps its dumps and its log gzipped and, in run.json, its command, the text of
    every include and what the deck printed, as no files of their own; tools/rerun.py writes the
    includes back and runs it again: a serial run is deterministic, so it prints the same result."""
    include = "# an include the run was given\n"
    out = run_deck("in.two_spheres", SHORT, {"extra.in": include}, tmp_path / "run")
    names = sorted(p.name for p in out.iterdir())
    assert names == ["dump.collision.gz", "log.liggghts.gz", "run.json"], names
    record = json.loads((out / "run.json").read_text())
    assert record["inputs"]["files"] == {"extra.in": include}
    assert "{run}" in " ".join(record["inputs"]["command"]) and str(out) not in " ".join(record["inputs"]["command"])
    printed = record["printed"]["restitution.txt"]
    assert math.isfinite(float(printed))
    again = tmp_path / "again"
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "rerun.py"), str(out), str(again)], capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (again / "extra.in").read_text() == include
    assert (again / "restitution.txt").read_text() == printed


def test_launch_failure_is_retried_then_reported(engine, tmp_path, monkeypatch, capfd):
    """MPI that cannot initialise (here: a point-to-point layer that does not exist, a real
    MPI_Init failure before LIGGGHTS reads a line) is a failure outside the run: it is tried
    LAUNCH_ATTEMPTS times, each retry said on stderr, then reported; nothing is left at dest."""
    monkeypatch.setenv("OMPI_MCA_pml", "no_such_component")
    with pytest.raises(EngineFailure, match=f"could not be launched \\({LAUNCH_ATTEMPTS} attempts\\)"):
        run_deck("in.two_spheres", SHORT, {}, tmp_path / "run")
    err = capfd.readouterr().err
    assert err.count("failed before the engine started") == LAUNCH_ATTEMPTS
    assert not (tmp_path / "run").exists()
    assert list(tmp_path.iterdir()) == []


def test_run_that_fails_by_itself_is_not_retried(engine, tmp_path, capfd):
    """A deck error (an unknown law include) is the run's own failure: one attempt, no retry."""
    with pytest.raises(EngineFailure, match="LIGGGHTS failed on in.two_spheres"):
        run_deck("in.two_spheres", {**SHORT, "law": "no_such_law"}, {}, tmp_path / "run")
    assert "failed before the engine started" not in capfd.readouterr().err
    assert not (tmp_path / "run").exists()


def test_result_folder_follows_the_umask(engine, tmp_path):
    """A finished run's folder is as readable as the umask says (0755 under umask 022), not mkdtemp's
    private 0700: on a shared cluster filesystem the group must be able to read results."""
    old = os.umask(0o022)
    try:
        out = run_deck("in.two_spheres", SHORT, {}, tmp_path / "run")
    finally:
        os.umask(old)
    assert (out.stat().st_mode & 0o777) == 0o755


def test_sigkill_leaves_no_result_and_no_litter(engine, tmp_path):
    """A run killed with SIGKILL (the Python process and its engine) leaves no result folder; its
    scratch folder, which it had no chance to remove, is swept by the next run of the same target
    and by the workflow's start (sweep_scratch), after which nothing but the new result is left."""
    dest = tmp_path / "run"
    code = (
        "from liggghts_inputs.engine.launch import run_deck\n"
        f"run_deck('in.two_spheres', {{'law': 'gaebler', 'v': '1.0', 'tend': '1.0'}}, {{}}, {str(dest)!r})\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True)
    deadline = time.time() + 60
    while time.time() < deadline and not list(tmp_path.glob(".run.tmp-*/dump.collision")):
        time.sleep(0.05)
    assert list(tmp_path.glob(".run.tmp-*/dump.collision")), "the run did not start"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(0.2)
    assert not dest.exists()
    stale = list(tmp_path.glob(".run.tmp-*"))
    assert len(stale) == 1  # the litter SIGKILL leaves ...
    session = Path((stale[0] / "ompi_session_dir.txt").read_text().strip())
    assert session.is_dir()  # (and its private OpenMPI session directory)
    assert sweep_scratch(tmp_path) == stale  # ... the workflow's start removes
    assert list(tmp_path.iterdir()) == [] and not session.exists()
    # and a rerun of the same target removes its own killed scratch before it starts
    (tmp_path / ".run.tmp-killed").mkdir()  # (one with no lock file, an hour old: killed before its lock)
    os.utime(tmp_path / ".run.tmp-killed", (time.time() - 3600, time.time() - 3600))
    run_deck("in.two_spheres", SHORT, {}, dest)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]
    assert not (dest / "ompi_session_dir.txt").exists()


def test_long_run_reports_its_progress(engine, tmp_path, monkeypatch, capfd):
    """A run that lasts longer than the progress interval says how much it has simulated and how
    long it has left, on stderr and in the job's log; here every 0.2 s of a bed settling run."""
    import liggghts_inputs.engine.launch as eng
    from liggghts_inputs.beds import Bed
    from liggghts_inputs.config import Settings
    from liggghts_inputs.runs.impact import Settling, simulate_settling

    monkeypatch.setattr(eng, "PROGRESS_EVERY", 0.2)
    s = Settings(shipped_config())
    bed = Bed(s.materials["nylon"], s.materials["perspex"], layers=3, width=7)
    job_log = tmp_path / "job.log"
    simulate_settling(
        Settling("gaebler", bed, s.materials["steel"], t_settle=0.2, t_check=0.01), tmp_path / "bed", job_log=job_log
    )
    err = capfd.readouterr().err
    assert "[engine] in.bed_settle: simulated" in err and "ms (" in err and "s left" in err
    assert "[engine] in.bed_settle: simulated" in job_log.read_text()
