"""Two workflows in one checkout, workflows that are interrupted, and a disk that runs full: a live
run's scratch directory is never removed and a dead run's always is; a stopped workflow's targets
are made again by the next plain command; a killed workflow's locks do not block the next one; a run
on a full disk keeps nothing and says where (liggghts_inputs/engine/scratch.py, rules/locks.py)."""

from __future__ import annotations

import contextlib
import gzip
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path
from types import SimpleNamespace

import pytest

from liggghts_inputs.engine import scratch
from rules import locks
from tools.digest import digest_tree

ROOT = Path(__file__).resolve().parent.parent
STAMPS = ("results/.sources/run.json", "results/.sources/summary.json")
#: a bed whose settling runs some seconds (the thesis's nine-layer nylon bed)
BED = "results/beds/gaebler/nylon-42x1x9"
COLLISION = "results/collisions/hertz/sphere-sphere/steel-nylon/v1.234/summary.json"


def _hold(code: str) -> subprocess.Popen:
    """A Python process that runs ``code`` and then waits to be killed (it prints 'ready' first)."""
    prog = f"import time\n{code}\nprint('ready', flush=True)\ntime.sleep(600)\n"
    proc = subprocess.Popen([sys.executable, "-c", prog], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "ready"
    return proc


def _kill(proc: subprocess.Popen) -> None:
    proc.kill()
    proc.wait()


def test_a_live_runs_scratch_is_never_swept_and_a_dead_ones_is(tmp_path):
    """A scratch directory whose run holds its lock survives every sweep; once that process is
    SIGKILLed the next sweep removes it. A directory without a lock file is a run between its mkdtemp
    and its lock while it is young (kept), and a dead one when old (removed)."""
    dest = tmp_path / "run"
    proc = _hold(
        f"from liggghts_inputs.engine.scratch import Scratch\nbox = Scratch(__import__('pathlib').Path({str(dest)!r}))"
    )
    live = list(tmp_path.glob(".run.tmp-*"))
    assert len(live) == 1 and (live[0] / scratch.LOCK_NAME).exists()
    young = tmp_path / ".young.tmp-x"
    young.mkdir()
    old = tmp_path / ".old.tmp-x"
    old.mkdir()
    os.utime(old, (time.time() - 3600, time.time() - 3600))
    try:
        assert scratch.sweep(tmp_path) == [old]
        assert scratch.sweep_of(dest) == [] and live[0].is_dir() and young.is_dir()
    finally:
        _kill(proc)
    assert scratch.sweep(tmp_path) == live
    assert sorted(p.name for p in tmp_path.iterdir()) == [young.name]


def test_a_scratch_directory_taken_by_a_sweep_before_its_lock_is_made_again(tmp_path, monkeypatch):
    """The one instant a sweep could take a live run's directory (between mkdtemp and the lock): the
    run sees its lock file is gone and makes another directory, so that it never works in a removed one."""
    real = scratch.fcntl.flock
    calls = []

    def flock_after_a_sweep(fd, op):
        if not calls:  # the first lock: a sweep removed the directory just before it
            calls.append(fd)
            for d in tmp_path.glob(".run.tmp-*"):
                scratch.remove(d)
        return real(fd, op)

    monkeypatch.setattr(scratch.fcntl, "flock", flock_after_a_sweep)
    with scratch.Scratch(tmp_path / "run") as box:
        assert box.path.is_dir() and (box.path / scratch.LOCK_NAME).exists()
        assert len(list(tmp_path.glob(".run.tmp-*"))) == 1
    assert list(tmp_path.iterdir()) == []


def _dump(snapshots: int, atoms: int) -> bytes:
    out = []
    for step in range(snapshots):
        out += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(atoms), "ITEM: BOX BOUNDS ff ff ff"]
        out += ["0 1", "0 1", "0 1", "ITEM: ATOMS id x"]
        out += [f"{i} {0.123456789 * i:.17g}" for i in range(atoms)]
    return ("\n".join(out) + "\n").encode()


@pytest.mark.parametrize("chunk", [7, 4096, 1 << 20])
def test_a_dump_that_lost_a_write_is_not_whole(tmp_path, chunk):
    """A LIGGGHTS text dump holds, per snapshot, 9 lines and one per atom: a whole one passes (read in
    any chunk size), one that lost a 4 kB buffer in the middle (a full disk) or ends inside a line fails."""
    data = _dump(30, 50)

    def problem(blob):
        check = scratch.DumpCheck()
        for i in range(0, len(blob), chunk):
            check.feed(blob[i : i + chunk])
        return check.problem()

    assert problem(data) is None
    assert "lines where its snapshot headers call for" in problem(data[:20000] + data[24096:])
    assert problem(data[:-3]) == "it ends inside a line"
    (tmp_path / "dump.x").write_bytes(data[:5000] + data[9096:])
    assert scratch.check_dump(tmp_path / "dump.x") is not None


def _persistence(tmp_path: Path, name: str) -> SimpleNamespace:
    state = tmp_path / ".snakemake"
    (state / "locks").mkdir(parents=True, exist_ok=True)
    lock = state / "locks" / f"{name}.input.lock"
    lock.write_text("results/x\n")
    return SimpleNamespace(_lockfile={"input": str(lock)}, path=str(state))


def test_a_dead_workflows_locks_are_cleared_and_a_live_ones_are_kept(tmp_path):
    """A workflow registers its lock files and holds the registration's flock while it lives: the
    next workflow removes the locks of a dead one (and only the files it wrote), never a live one's."""
    state = tmp_path / ".snakemake"
    codes = []
    for name in ("0", "1"):
        p = _persistence(tmp_path, name)
        codes.append(
            f"from types import SimpleNamespace\nfrom rules import locks\n"
            f"locks.register(SimpleNamespace(_lockfile={p._lockfile!r}, path={p.path!r}))"
        )
    dead, live = _hold(codes[0]), _hold(codes[1])
    try:
        assert locks.clear_stale(state) == []  # both alive
        _kill(dead)
        assert locks.clear_stale(state) == [state / "locks" / "0.input.lock"]
        assert (state / "locks" / "1.input.lock").exists()
    finally:
        _kill(live)
    # a lock file of the same name written since by another workflow is not the dead one's
    (state / "locks" / "1.input.lock").unlink()
    (state / "locks" / "1.input.lock").write_text("results/y\n")
    assert locks.clear_stale(state) == [] and (state / "locks" / "1.input.lock").exists()


def test_snakemake_still_removes_every_workflows_locks_at_its_end(tmp_path):
    """The defect rules/locks.py works around: the pinned Snakemake's FilePersistence._delete_locks
    removes the whole lock directory, another workflow's lock files with its own. When this fails,
    Snakemake has fixed it: drop the replacement of _delete_locks (and this test)."""
    code = textwrap.dedent(
        f"""
        import os
        from snakemake.persistence.file import FilePersistence
        lockdir = {str(tmp_path / "locks")!r}
        os.makedirs(lockdir)
        own, other = os.path.join(lockdir, "0.input.lock"), os.path.join(lockdir, "1.input.lock")
        for p in (own, other):
            open(p, "w").write("results/x\\n")
        class P:
            _lockdir = lockdir
            _lockfile = {{"input": own}}
        FilePersistence._delete_locks(P())
        print("other lock kept" if os.path.exists(other) else "other lock removed")
        """
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert "other lock removed" in out.stdout, out.stdout + out.stderr
    assert locks.install()  # the replacement installs on this Snakemake
    from snakemake.persistence.file import FilePersistence

    assert FilePersistence._delete_locks is locks._delete_locks
    # and `snakemake --unlock` (cleanup_locks) still removes every lock file, its own or not
    lockdir = tmp_path / "unlock"
    lockdir.mkdir()
    (lockdir / "0.input.lock").write_text("results/x\n")
    FilePersistence.cleanup_locks(SimpleNamespace(_lockdir=str(lockdir), _lockfile={}))
    assert not lockdir.exists()


def test_the_profiles_rerun_incomplete_jobs():
    """An interrupted workflow's incomplete outputs are made again without a flag, locally and on SLURM."""
    import yaml

    for profile in ("default", "slurm"):
        assert yaml.safe_load((ROOT / "profiles" / profile / "config.yaml").read_text())["rerun-incomplete"] is True


# --- the real engine and real workflows ----------------------------------------------------------


def _cmd(work: Path, *targets: str) -> list[str]:
    return [
        sys.executable,
        "-m",
        "snakemake",
        *targets,
        "-c1",
        "--snakefile",
        str(ROOT / "Snakefile"),
        "--directory",
        str(work),
    ]


def _run(work: Path, *targets: str) -> subprocess.CompletedProcess:
    return subprocess.run(_cmd(work, *targets), capture_output=True, text=True, env=_env())


def _start(work: Path, *targets: str, log: Path) -> subprocess.Popen:
    """A workflow in a session of its own (so that a signal to its group is what Ctrl-C sends), with
    SIGINT as a terminal has it (a suite started in the background inherits it ignored)."""
    return subprocess.Popen(
        _cmd(work, *targets),
        stdout=open(log, "w"),
        stderr=subprocess.STDOUT,
        env=_env(),
        start_new_session=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def _env() -> dict:
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _wait_for_scratch(work: Path, target_dir: str, proc: subprocess.Popen, timeout: float = 120) -> Path:
    """The scratch directory of the run of ``target_dir``'s run/, once its engine has started."""
    deadline = time.time() + timeout
    while time.time() < deadline and proc.poll() is None:
        found = [p for p in (work / target_dir).glob(".run.tmp-*") if (p / "log.liggghts").exists()]
        if found:
            return found[0]
        time.sleep(0.1)
    raise AssertionError(f"the run of {target_dir} did not start (workflow exit {proc.poll()})")


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def _bed_digest(work: Path) -> dict:
    return {k: v for k, v in digest_tree(work / "results").items() if k.startswith("beds/")}


@pytest.fixture(scope="module")
def solo_bed(tmp_path_factory, engine):
    """The bed settled by a workflow with nothing else running: what every recovery must give."""
    work = tmp_path_factory.mktemp("solo")
    proc = _run(work, f"{BED}/summary.json")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return _bed_digest(work)


def _ready(work: Path) -> dict[str, int]:
    """The source stamps built (as after any earlier target), with their modification times."""
    proc = _run(work, *STAMPS)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return {s: (work / s).stat().st_mtime_ns for s in STAMPS}


@pytest.mark.workflow
def test_a_second_workflow_leaves_the_first_ones_live_run_alone(tmp_path, solo_bed):
    """A bed settling (some seconds) in one workflow and, started while its engine runs, a second
    workflow in the same directory that builds a collision. The second one's start sweeps a dead run's
    scratch directory but not the first one's live one; both finish, and the bed is byte for byte the
    bed settled alone."""
    work = tmp_path / "work"
    work.mkdir()
    _ready(work)
    first = _start(work, f"{BED}/summary.json", log=tmp_path / "first.log")
    live = _wait_for_scratch(work, BED, first)
    dead = work / "results" / "collisions" / ".run.tmp-killed"
    dead.mkdir(parents=True)
    (dead / scratch.LOCK_NAME).write_text("host 1\n")  # a lock file nobody holds: a killed run's
    second = _run(work, COLLISION)
    assert second.returncode == 0, second.stderr[-3000:]
    out = second.stdout + second.stderr
    assert f"removed the scratch directory of a killed run: {dead.relative_to(work)}" in out
    assert str(live.name) not in out
    assert first.wait(timeout=300) == 0, (tmp_path / "first.log").read_text()[-3000:]
    assert (work / COLLISION).exists()
    assert _bed_digest(work) == solo_bed
    assert not list((work / "results").rglob(".*.tmp-*"))


@pytest.mark.workflow
def test_an_interrupted_workflow_resumes_with_the_same_command(tmp_path, solo_bed):
    """Ctrl-C (SIGINT to the workflow's process group) while the engine settles a bed, then SIGKILL of
    the Snakemake process alone while it settles it again: neither leaves a result, and each time the
    same plain command afterwards goes on (no --unlock, no --rerun-incomplete), runs nothing that had
    finished and gives the bed byte for byte as it settles alone."""
    work = tmp_path / "work"
    work.mkdir()
    stamps = _ready(work)
    target = f"{BED}/summary.json"
    # Ctrl-C: LIGGGHTS catches SIGINT, ends the run early and exits 0; the launcher keeps nothing of it
    proc = _start(work, target, log=tmp_path / "int.log")
    _wait_for_scratch(work, BED, proc)
    time.sleep(0.5)
    os.killpg(proc.pid, signal.SIGINT)
    assert proc.wait(timeout=120) != 0
    text = (tmp_path / "int.log").read_text()
    assert "was stopped by SIGINT or SIGTERM before its end" in text, text[-3000:]
    assert not (work / BED / "run").exists() and not (work / target).exists()
    assert not list((ROOT / "liggghts_inputs").glob("restart_forced_liggghts_*.data"))
    # SIGKILL of Snakemake alone: its locks, its incomplete marks and its engine (orphaned) stay
    proc = _start(work, target, log=tmp_path / "kill.log")
    orphan = _wait_for_scratch(work, BED, proc)
    proc.kill()
    proc.wait()
    assert list((work / ".snakemake" / "locks").glob("*.lock")), "a SIGKILLed workflow leaves its locks"
    again = _run(work, target)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "removed the lock of a killed workflow" in again.stderr
    assert _bed_digest(work) == solo_bed
    assert {s: (work / s).stat().st_mtime_ns for s in STAMPS} == stamps  # finished runs not rerun
    # the orphaned engine keeps its scratch directory while it runs; once it has ended (killed here
    # rather than waited for: its settling has nothing more to show), a sweep takes it
    if orphan.exists():
        assert scratch.remove_if_dead(orphan) is False or not _group_alive(proc.pid)
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGKILL)
    deadline = time.time() + 60
    while time.time() < deadline and scratch.remove_if_dead(orphan) is False:
        time.sleep(0.2)
    assert not orphan.exists()


@pytest.fixture
def small_disk(tmp_path):
    """A 3 MB tmpfs: a real filesystem that runs full (mounting needs root, as `make test` runs in CI)."""
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    mnt = tmp_path / "disk"
    mnt.mkdir()
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=3m", "tmpfs", str(mnt)], check=True)
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


def test_a_run_on_a_full_disk_keeps_nothing_and_says_where(engine, small_disk):
    """A collision whose every-step dump (about 60 MB a second of simulated time) cannot fit in 3 MB:
    the engine carries on regardless, the launcher sees the disk run full, raises DiskFull naming the
    run's path and the free space, and leaves nothing at the destination, nor a scratch directory."""
    from liggghts_inputs.engine.launch import run_deck

    dest = small_disk / "run"
    with pytest.raises(scratch.DiskFull) as err:
        run_deck("in.two_spheres", {"law": "gaebler", "v": "1.0", "tend": "0.3"}, {}, dest)
    message = str(err.value)
    assert f"no space left for the run of in.two_spheres at {dest}" in message and "MB free" in message
    assert "run the same command again" in message
    assert list(small_disk.iterdir()) == []
    # and a run that fits afterwards is whole
    out = run_deck("in.two_spheres", {"law": "gaebler", "v": "1.0", "tend": "1e-6"}, {}, dest)
    assert json.loads((out / "run.json").read_text())["engine_failure"] is None
    check = scratch.DumpCheck()
    with gzip.open(out / "dump.collision.gz") as fh:
        check.feed(fh.read())
    assert check.lines > 0 and check.problem() is None


def test_the_workflow_says_once_that_the_disk_ran_full(tmp_path, monkeypatch):
    """The Snakefile's onerror note. Snakemake 9 runs each job in a process of its own and writes a
    job's error into the workflow's log only after onerror, so a DiskFull records itself in the file
    the workflow names (scratch.DISK_FULL_RECORD), and the note reads it; the workflow's log (a list
    of paths in Snakemake 9) is read too. Any other failure gives no note."""
    record = tmp_path / "disk-full.txt"
    monkeypatch.setenv(scratch.DISK_FULL_RECORD, str(record))
    assert scratch.full_disk_note([], tmp_path) is None
    scratch.DiskFull("no space left for the run of in.bed_settle at x")
    assert "in.bed_settle at x" in record.read_text()
    assert f"The disk that holds {tmp_path.resolve()} ran full" in scratch.full_disk_note([], tmp_path)
    record.unlink()
    log = tmp_path / "snakemake.log"
    log.write_text("DiskFull in file rules/fouling.smk, line 81:\nno space left for the run of in.bed_settle at x\n")
    note = scratch.full_disk_note([str(log)], tmp_path)
    assert note and f"The disk that holds {tmp_path.resolve()} ran full" in note and "MB free there now" in note
    assert scratch.full_disk_note(str(log), tmp_path) == note
    log.write_text("RuntimeError: something else\n")
    assert scratch.full_disk_note([str(log)], tmp_path) is None


def test_a_refused_workflow_is_told_which_live_one_holds_its_files(tmp_path):
    """Snakemake refuses a workflow whose files a live one has locked, and suggests --unlock; the
    note names the live workflow (its registration's flock is held) and says not to unlock, and says
    nothing once that workflow is dead."""
    owners = tmp_path / ".snakemake" / locks.OWNERS
    owners.mkdir(parents=True)
    reg = owners / "otherhost-4242.json"
    reg.write_text(json.dumps({"host": "otherhost", "pid": 4242, "locks": {}}))
    live = _hold(f"import fcntl, os\nfd = os.open({str(reg)!r}, os.O_RDWR)\nfcntl.flock(fd, fcntl.LOCK_EX)")
    try:
        note = locks.overlap_note(tmp_path / ".snakemake")
        assert note and "process 4242 on otherhost" in note and "Do not use --unlock" in note
    finally:
        _kill(live)
    assert locks.overlap_note(tmp_path / ".snakemake") is None
