"""How a run is launched: running LIGGGHTS on a deck and its includes (written by
:mod:`liggghts_inputs.engine.includes`).

A run happens in a fresh scratch directory beside its destination, locked by the run for its
lifetime (:mod:`liggghts_inputs.engine.scratch`); only a run that finished and whose files are whole is
moved into place, so a failed, interrupted or disk-starved run leaves nothing half-written behind (a
SIGKILLed run's scratch directory is swept when the same run, or a workflow, starts again; a live
run's never is). Serial runs are isolated MPI singletons; launch failures outside the run are
retried a bounded number of times.

A finished run directory holds the engine's own outputs (dumps, gzipped, as
``dump.<name>.gz``; restarts, gzipped, as ``<name>.restart.gz``: :func:`staged_restart`), its log
(gzipped, ``log.liggghts.gz``: :func:`read_log`), and
``run.json``: what was run (deck, variables, parameters, the command and the text of every include
it read, ``inputs``), on how many ranks, its provenance, what the engine itself reported and the
text the deck printed (``printed``). A results tree of thousands of runs stays small that way (one
file per include or printed line would take a file system block each); ``tools/rerun.py`` writes
the includes back out and runs a recorded run again by hand. Reading the dumps is the
analysis side's work (:mod:`postprocess`); nothing here reads them.
"""

from __future__ import annotations

import gzip
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from liggghts_inputs.engine import scratch
from liggghts_inputs.engine.scratch import SESSION_NOTE, SESSION_PREFIX, Scratch
from liggghts_inputs.physics.materials import InputError

ROOT = Path(__file__).resolve().parents[2]
DECKS = Path(__file__).resolve().parents[1]  # (liggghts_inputs/: the decks and their include folders)
ENGINE = ROOT / "build" / "bin" / "liggghts"


class EngineFailure(RuntimeError):
    """LIGGGHTS stopped with an error or a crash; ``run_dir`` holds the failed run when it was kept."""

    def __init__(self, message: str, run_dir: Path | None = None):
        super().__init__(message)
        self.run_dir = run_dir


class EngineInterrupted(EngineFailure):
    """LIGGGHTS was stopped by a signal before the end of its run (nothing of the run is kept)."""


def engine_path() -> Path:
    """The built engine, or a clear error naming the command that builds it."""
    exe = Path(os.environ.get("BED_IMPACT_LIGGGHTS", ENGINE))
    if not (exe.exists() and os.access(exe, os.X_OK)):
        raise FileNotFoundError(f"LIGGGHTS engine not found at {exe}: run `make engine` first")
    return exe


#: a launch that failed before LIGGGHTS read its input is tried this many times in all
LAUNCH_ATTEMPTS = 3
#: what OpenMPI prints when a process could not be started or could not initialise MPI: a failure
#: outside the run (LIGGGHTS buffers its log, so an engine that aborts may leave an empty log;
#: the decision rests on MPI's own words, and an abort by LIGGGHTS itself is never retried)
LAUNCH_FAILURE = re.compile(
    r"MPI_INIT failed|error occurred in MPI_Init|orte_init|ompi_rte_init|"
    r"Unable to start a daemon|ORTE (?:was|has) (?:unable|lost)|"
    r"unable to launch|pmix_init|PMIx server",
    re.IGNORECASE,
)
ENGINE_ABORT = "MPI_ABORT was invoked"
#: what LIGGGHTS prints on stdout when it gets SIGINT or SIGTERM (a Ctrl-C, SLURM's end of a job): it
#: then ends the run early, writes a forced restart into its working directory (the deck directory)
#: and exits with status 0, so that only these words tell an interrupted run from a finished one
ENGINE_INTERRUPTED = "SIGINT/SIGTERM caught"
#: the forced restart it writes then (src/output.cpp), never wanted
FORCED_RESTART = "restart_forced_liggghts_*.data"
#: a run that lasts longer than this says how far it has got, this often [s] (env BED_IMPACT_PROGRESS_EVERY)
PROGRESS_EVERY = float(os.environ.get("BED_IMPACT_PROGRESS_EVERY", "15"))
#: how often [s] a running run's free disk space is sampled (liggghts_inputs.engine.scratch.SpaceWatch)
WATCH_EVERY = 0.5
#: the record of a finished run, written last into its directory (the simulation job's output)
RUN_RECORD = "run.json"
#: dumps are stored gzipped (a text dump of every step compresses about tenfold)
DUMP_PREFIX = "dump."


#: the variables of SLURM's and PMI's process management a serial run does without
SCHEDULER_PREFIXES = ("SLURM_", "PMI_", "PMIX_")


def engine_env(ranks: int = 1, session_base: Path | None = None) -> dict:
    """The environment of an engine process.

    A serial run is an MPI singleton. By default OpenMPI's singleton forks an ``orted`` daemon of
    its own inside ``MPI_Init``, and that fork is what fails on a loaded machine ("Unable to start
    a daemon on the local node"). ``ess_singleton_isolated`` makes the singleton run without any
    daemon (LIGGGHTS never spawns processes, the one thing an isolated singleton cannot do), which
    is cheaper than starting every serial run through ``mpirun`` and needs no launcher at all.
    Its messaging layer is set to what one process needs (ob1 over ``self``) unless the environment
    says otherwise. Runs on several ranks go through ``mpirun`` (:func:`engine_command`) with
    OpenMPI's own choices (on a cluster: its network).

    ``session_base``: OpenMPI's session directory for this run alone. By default every singleton of
    a user shares /tmp/ompi.<host>.<uid>/jf.0, which one run's clean-up can remove while another
    creates its own below it ("orte_session_dir failed"; open-mpi/ompi#3818): seen once in a
    `make figures` of 657 jobs, and retried. A private base removes the race.
    """
    env = dict(os.environ)
    if ranks == 1:
        # inside a SLURM job step OpenMPI would take SLURM's process-management variables as an
        # instruction to wire up through PMI ("OMPI was not built with SLURM's PMI support"): a
        # serial run is a process of its own, and sees none of them
        for key in [k for k in env if k.startswith(SCHEDULER_PREFIXES)]:
            del env[key]
        env["OMPI_MCA_ess_singleton_isolated"] = "1"
        # one process talks only to itself: the ob1 messaging layer over the `self` transport;
        # OpenMPI's default selection probes the network layers (UCX, OFI) first, which costs
        # 0.2 s of every run's start (measured: 0.23 s -> 0.03 s), a minute over `make figures`
        env.setdefault("OMPI_MCA_pml", "ob1")
        env.setdefault("OMPI_MCA_btl", "self")
    if session_base is not None:
        env["OMPI_MCA_orte_tmpdir_base"] = str(session_base)
    return env


def resolve_launcher(launcher: str) -> str:
    """``auto`` (config mpi.launcher's default): ``srun`` inside a SLURM job (SLURM_JOB_ID set and
    srun found), OpenMPI's ``mpirun`` elsewhere; any other name as it is."""
    if launcher == "auto":
        return "srun" if os.environ.get("SLURM_JOB_ID") and shutil.which("srun") else "mpirun"
    return launcher


def engine_command(ranks: int = 1, launcher: str = "mpirun") -> list[str]:
    """The command that starts the engine on ``ranks`` MPI ranks.

    ``launcher`` is Snakemake's ``resources.mpi`` of the job (config ``mpi.launcher``): OpenMPI's
    ``mpirun`` on one machine (as root it needs --allow-run-as-root; --oversubscribe lets a test
    run 2 ranks on a busy machine), or ``srun`` inside a SLURM allocation, which is started as
    ``srun -n N``. One rank needs no launcher (an isolated singleton, :func:`engine_env`)."""
    exe = str(engine_path())
    if ranks == 1:
        return [exe]
    launcher = resolve_launcher(launcher)
    path = shutil.which(launcher)
    if path is None:
        raise FileNotFoundError(
            f"MPI launcher {launcher!r} not found: a run on {ranks} ranks needs it "
            "(OpenMPI's mpirun: Debian package openmpi-bin, which `make engine` installs)"
        )
    if Path(launcher).name in ("mpirun", "mpiexec"):
        root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
        return [path, *root, "--oversubscribe", "-np", str(ranks), exe]
    return [path, "-n", str(ranks), exe]


def _launch_failed(proc: subprocess.CompletedProcess, screen: Path) -> bool:
    """Did the process fail before the run began, for a reason outside it (MPI could not start)?"""
    if proc.returncode <= 0:  # success, or killed by a signal: not a launch failure
        return False
    text = proc.stderr + proc.stdout + (screen.read_text(errors="replace") if screen.exists() else "")
    return ENGINE_ABORT not in text and LAUNCH_FAILURE.search(text) is not None


def _simulated_time(log: Path) -> float | None:
    """The simulated time [s] of the last thermo line in a LIGGGHTS log (decks with a `time` column)."""
    try:
        lines = log.read_text(errors="replace").splitlines()
    except FileNotFoundError:
        return None
    col = None
    last = None
    for line in lines:
        words = line.split()
        if words[:1] == ["Step"]:
            col = words.index("Time") if "Time" in words else None
        elif col is not None and len(words) > col:
            try:
                last = float(words[col])
            except ValueError:
                col = None
    return last


def _run_total_time(variables: dict) -> tuple[float | None, bool]:
    """How long a deck simulates [s], from its variables, and whether that is only an upper bound
    (a rebound run ends by itself, at the latest at t_max)."""

    def num(key):
        try:
            return float(variables.get(key, 0))
        except (TypeError, ValueError):
            return 0.0

    if num("t_end") > 0:
        return num("t_end"), False
    if num("t_max") > 0:
        return num("t_max"), True
    if num("tend") > 0:
        return num("tend"), False
    if num("t_settle") > 0:
        return num("t_settle") + num("t_check"), False
    return None, False


def _progress(deck: str, log: Path, total: tuple[float | None, bool], elapsed: float) -> str:
    t, (t_total, bound) = _simulated_time(log), total
    if t is None or not t_total:
        return f"[engine] {deck}: running for {elapsed:.0f} s"
    if bound:
        return (
            f"[engine] {deck}: simulated {1e3 * t:.4g} ms in {elapsed:.0f} s "
            f"(it ends by itself, at the latest at {1e3 * t_total:.4g} ms)"
        )
    frac = min(max(t / t_total, 0.0), 1.0)
    left = f", about {elapsed * (1 - frac) / frac:.0f} s left" if frac > 0 else ""
    return (
        f"[engine] {deck}: simulated {1e3 * t:.4g} of {1e3 * t_total:.4g} ms ({100 * frac:.0f} %), "
        f"{elapsed:.0f} s elapsed{left}"
    )


def _say(message: str, job_log: Path | None) -> None:
    """A line on stderr and, when there is one, in the job's log."""
    print(message, file=sys.stderr, flush=True)
    if job_log is not None:
        with open(job_log, "a") as fh:
            fh.write(message + "\n")


def _launch(
    args,
    env,
    deck: str,
    log: Path,
    total: tuple[float | None, bool],
    job_log: Path | None = None,
    pass_fds: tuple[int, ...] = (),
    watch: scratch.SpaceWatch | None = None,
) -> subprocess.CompletedProcess:
    """Run the engine; a run that lasts longer than PROGRESS_EVERY says on stderr and in the job's
    log every PROGRESS_EVERY seconds how much time it has simulated and about how long it has left.
    ``pass_fds``: descriptors the engine inherits (the scratch directory's lock); ``watch`` samples
    the free space under the run twice a second (:class:`liggghts_inputs.engine.scratch.SpaceWatch`), and
    the engine is stopped as soon as the disk has run full (it would carry on, dropping its output)."""
    t0 = time.monotonic()
    said = t0
    proc = subprocess.Popen(
        args,
        cwd=DECKS,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        pass_fds=pass_fds,
    )
    while True:
        try:
            out, err = proc.communicate(timeout=WATCH_EVERY if watch is not None else PROGRESS_EVERY)
            if watch is not None:
                watch.check()
            return subprocess.CompletedProcess(args, proc.returncode, out, err)
        except subprocess.TimeoutExpired:
            if watch is not None:
                watch.check()
                if watch.ran_full:  # what it writes now is lost: the run cannot be a result
                    proc.kill()
                    out, err = proc.communicate()
                    return subprocess.CompletedProcess(args, proc.returncode, out, err)
            if time.monotonic() - said >= PROGRESS_EVERY:
                said = time.monotonic()
                _say(_progress(deck, log, total, said - t0), job_log)
        except BaseException:
            proc.kill()
            proc.wait()
            raise


def _failure_tail(work: Path, log_name: str, stderr: str) -> str:
    tail = ""
    for name in ("screen.txt", log_name):  # the error line is in one of them
        if (work / name).exists():
            lines = (work / name).read_text(errors="replace").splitlines()
            if lines:
                tail = "\n".join(lines[-15:])
                break
    return f"{tail}\n{stderr[-2000:]}"


#: a dump below this size [bytes] is gzipped at level 9, a larger one at level 1
SMALL_DUMP = 1 << 20


def _compress_dumps(work: Path) -> dict[str, str]:
    """gzip every dump of a run in place (dump.x -> dump.x.gz); the readers open either. A large dump
    (every step of a collision, a picture sequence) at level 1: three times faster than 6, about a
    tenth larger; a small one (a final state, a thinned incident) at level 9: on the studies' 7 662
    dumps under 1 MB, 147 MB on disk instead of 170, for 5 ms a dump. Each dump's lines are counted
    against its snapshot headers on the way (:class:`liggghts_inputs.engine.scratch.DumpCheck`); returns
    the dumps that are not whole, with what is wrong with each."""
    broken = {}
    for path in sorted(work.glob(DUMP_PREFIX + "*")):
        if path.suffix == ".gz" or not path.is_file():
            continue
        level = 9 if path.stat().st_size < SMALL_DUMP else 1
        check = scratch.DumpCheck()
        with open(path, "rb") as src, gzip.open(path.with_name(path.name + ".gz"), "wb", compresslevel=level) as dst:
            for data in iter(lambda: src.read(1 << 20), b""):
                check.feed(data)
                dst.write(data)
        path.unlink()
        if check.problem():
            broken[path.name] = check.problem()
    return broken


RESTART_SUFFIX = ".restart"


def compress_restarts(work: Path) -> None:
    """gzip every restart of a run in place (bed.restart -> bed.restart.gz, level 9, without a name or
    time in the header: the same restart gives the same bytes, so its sha256 in the provenance of the
    runs that read it is the restart's). A settled bed's restart is binary and compresses 4 to 6 times
    (the studies' 198 restarts: 33 MB -> 6.6 MB); a run that reads one gets it back with
    :func:`staged_restart`."""
    for path in sorted(work.glob("*" + RESTART_SUFFIX)):
        with open(path, "rb") as src, open(path.with_name(path.name + ".gz"), "wb") as raw:
            with gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as dst:
                shutil.copyfileobj(src, dst, 1 << 20)
        path.unlink()


def staged_restart(run_dir: Path, name: str = "bed" + RESTART_SUFFIX) -> Path:
    """The restart ``name`` a finished run keeps in ``run_dir``: ``<name>.gz`` (run_deck's ``stage``
    decompresses it into the scratch directory of the run that reads it), or ``<name>`` as LIGGGHTS
    wrote it (a run directory from before restarts were gzipped)."""
    gz = Path(run_dir) / (name + ".gz")
    return gz if gz.exists() else Path(run_dir) / name


def stage_files(work: Path, stage: dict[str, Path]) -> None:
    """Write each staged file into the scratch directory ``work``: a ``.gz`` decompressed, another copied."""
    for name, source in stage.items():
        source = Path(source)
        opener = gzip.open if source.suffix == ".gz" else open
        with opener(source, "rb") as src, open(work / name, "wb") as dst:
            shutil.copyfileobj(src, dst, 1 << 20)


def _compress_log(work: Path, log_name: str) -> None:
    """gzip the run's log in place (log.liggghts -> log.liggghts.gz, level 6: a log is small)."""
    path = work / log_name
    if path.is_file():
        with open(path, "rb") as src, gzip.open(path.with_name(path.name + ".gz"), "wb") as dst:
            shutil.copyfileobj(src, dst, 1 << 20)
        path.unlink()


def read_log(run_dir: str | Path, log_name: str = "log.liggghts") -> str:
    """The text of a run's log: a finished run keeps it gzipped, a failed or running one plain."""
    run_dir = Path(run_dir)
    if (run_dir / f"{log_name}.gz").exists():
        with gzip.open(run_dir / f"{log_name}.gz", "rt", errors="replace") as f:
            return f.read()
    if (run_dir / log_name).exists():
        return (run_dir / log_name).read_text(errors="replace")
    raise FileNotFoundError(f"{run_dir}: no {log_name} (or {log_name}.gz) in this run directory")


def _fold_text_files(work: Path, files: dict[str, str], args: list[str]) -> tuple[dict, dict]:
    """The run's inputs (its command with ``{run}`` for the run directory, the text of each include)
    and what the deck printed (every ``*.txt`` it wrote), for ``run.json``; the files are removed."""
    inputs = {"command": [a.replace(str(work), "{run}") for a in args], "files": dict(files)}
    for name in files:
        (work / name).unlink(missing_ok=True)
    (work / "command.txt").unlink(missing_ok=True)
    printed = {}
    for path in sorted(work.glob("*.txt")):
        printed[path.name] = path.read_text(errors="replace")
        path.unlink()
    return inputs, printed


def _write_record(work: Path, record: dict) -> None:
    (work / RUN_RECORD).write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")


def record_only(dest: Path, record: dict) -> Path:
    """A run directory that holds only its ``run.json`` (a run the launcher decided not to start),
    moved into place as a finished run is: never half-written."""
    dest = Path(dest).resolve()
    dest.parent.mkdir(parents=True, exist_ok=True)
    scratch.sweep_of(dest)
    try:
        with Scratch(dest) as work:
            _write_record(work.path, record)
            _move_into_place(work, dest)
    except OSError as e:
        if scratch.is_full_error(e):
            raise scratch.disk_full(dest, "the record of a run", e) from e
        raise
    return dest


def _move_into_place(work: Scratch, dest: Path) -> None:
    """Rename the finished scratch directory to ``dest`` (replacing an older result); the lock file
    goes first, so that a result never holds one."""
    (work.path / scratch.LOCK_NAME).unlink()
    if dest.exists():
        shutil.rmtree(dest)
    work.path.rename(dest)


def read_record(run_dir: Path) -> dict:
    """The ``run.json`` of a finished run directory."""
    path = Path(run_dir) / RUN_RECORD
    if not path.exists():
        raise FileNotFoundError(f"{path}: no record of a finished run (the simulation has not run here)")
    return json.loads(path.read_text())


def _public_variables(variables: dict) -> dict:
    """Deck variables as recorded: ``{run}`` kept as the placeholder it is (the scratch path is gone)."""
    return {k: str(v) for k, v in variables.items()}


# long: one run's life in order (scratch, launch, checks, records, compression, the move into place) under one
#   scratch lock and one disk-full handler; half of it is the docstring
def run_deck(
    deck: str,
    variables: dict[str, object],
    files: dict[str, str],
    dest: Path,
    log_name: str = "log.liggghts",
    keep_failed: bool = False,
    ranks: int = 1,
    launcher: str = "mpirun",
    record: dict | None = None,
    finish=None,
    job_log: Path | None = None,
    stage: dict[str, Path] | None = None,
    simulated: float | None = None,
) -> Path:
    """Run ``liggghts_inputs/<deck>`` with ``-var`` overrides and move the run to ``dest``.

    Parameters
    ----------
    deck : str        deck file name inside liggghts_inputs/
    variables : dict  deck variables; ``{run}`` in a value stands for the run directory,
                      and ``out`` is set to it
    files : dict      extra files written into the run directory (name -> text)
    dest : Path       final directory; replaced only when the run succeeded, or, with
                      ``keep_failed``, by the failed run too (then :class:`EngineFailure` names it)
    ranks : int       MPI ranks (1: a serial, isolated singleton run)
    launcher : str    MPI launcher of a run on several ranks (:func:`engine_command`)
    record : dict     what the run is (parameters, provenance), written as ``run.json`` together
                      with the deck, its variables, the ranks, the launch attempts and
                      ``engine_failure`` (None, or the tail of the log of a kept failed run)
    finish : callable ``finish(run_dir) -> dict``: what the engine reported (text the deck
                      printed), read before the run is moved into place; stored as
                      ``run.json["engine"]``
    job_log : Path    the job's log: progress and retry lines go there as well as to stderr
    stage : dict      files another run keeps, written into the run directory for the engine to
                      read (name -> source; a ``.gz`` source decompressed) and removed when it has
                      run: a settled bed's gzipped restart (:func:`staged_restart`); recorded as
                      ``run.json["staged"]`` (``tools/rerun.py`` stages them again)
    simulated : float how long the deck simulates [s], for its progress line, where its variables do
                      not say it all (a pressed bed's press is in an include); None: from them

    Dumps and restarts are gzipped in the scratch directory before the move (:func:`_compress_dumps`,
    :func:`compress_restarts`).
    A launch that fails before the run began (OpenMPI says MPI could not start: MPI_Init failed,
    no daemon could be started) is outside the run: it is retried, up to
    ``LAUNCH_ATTEMPTS`` in all, each retry said on stderr and recorded in ``run.json["launch"]``.
    A run that started and then failed (a deck error, a crash, NaN) fails at once.
    """
    if not (isinstance(ranks, int) and ranks >= 1):
        raise InputError(f"ranks = {ranks!r}: the number of MPI ranks must be an integer >= 1")
    cmd = engine_command(ranks, launcher)
    dest = Path(dest).resolve()
    dest.parent.mkdir(parents=True, exist_ok=True)
    scratch.sweep_of(dest)  # this run's own, killed earlier
    # a short path in the system's temp (OpenMPI puts sockets there; a results path could be too long)
    session = Path(tempfile.mkdtemp(prefix=SESSION_PREFIX))
    try:
        with Scratch(dest) as box:
            work = box.path
            (work / SESSION_NOTE).write_text(str(session) + "\n")  # so that a sweep after SIGKILL finds it
            for name, text in files.items():
                (work / name).write_text(text)
            stage_files(work, stage or {})
            args = cmd + ["-echo", "none", "-screen", str(work / "screen.txt"), "-log", str(work / log_name)]
            args += ["-in", str(DECKS / deck)]
            for k, v in {**variables, "out": "{run}"}.items():
                args += ["-var", k, str(v).replace("{run}", str(work))]
            (work / "command.txt").write_text(" ".join(args) + "\n")
            watch = scratch.SpaceWatch(work)
            total = (simulated, False) if simulated else _run_total_time(variables)
            proc, launch = _launch_with_retries(args, ranks, session, deck, work / log_name, total, job_log, box, watch)
            full = {
                **(record or {}),
                "deck": deck,
                "variables": _public_variables(variables),
                "mpi_ranks": ranks,
                "launcher": resolve_launcher(launcher) if ranks > 1 else None,
                "launch": launch,
                **({"staged": {k: str(Path(v).resolve()) for k, v in stage.items()}} if stage else {}),
                "engine_failure": None,
            }
            for name in stage or {}:
                (work / name).unlink(missing_ok=True)
            if ENGINE_INTERRUPTED in proc.stdout + proc.stderr:
                _remove_forced_restarts(launch)
                raise EngineInterrupted(
                    f"LIGGGHTS on {deck} was stopped by SIGINT or SIGTERM before its end: nothing of the run "
                    f"was kept at {dest}; the next workflow runs it again"
                )
            if proc.returncode != 0:
                _failed(box, dest, deck, log_name, proc, launch, full, keep_failed, watch)
            _check_whole(work, dest, deck, log_name, watch)
            (work / SESSION_NOTE).unlink()
            if finish is not None:
                full["engine"] = finish(work)
            # a finished run keeps its log only: the screen output is the same text (a failed run keeps both)
            (work / "screen.txt").unlink(missing_ok=True)
            full["inputs"], full["printed"] = _fold_text_files(work, files, args)
            broken = _compress_dumps(work)
            if broken:
                raise _incomplete(dest, deck, broken, watch)
            compress_restarts(work)
            _compress_log(work, log_name)
            _write_record(work, full)
            _move_into_place(box, dest)
            return dest
    except OSError as e:
        if scratch.is_full_error(e):
            raise scratch.disk_full(dest, f"the run of {deck}", e) from e
        raise
    finally:
        shutil.rmtree(session, ignore_errors=True)


def _remove_forced_restarts(launch: dict) -> None:
    """The forced restarts an interrupted engine wrote into the deck directory during this run."""
    since = time.time() - launch["wall_s"] - 1.0
    for path in DECKS.glob(FORCED_RESTART):
        try:
            if path.stat().st_mtime >= since:
                path.unlink()
        except FileNotFoundError:
            pass


def _launch_with_retries(args, ranks, session, deck, log, total, job_log, box, watch):
    """Start the engine, again when the launch failed outside the run (up to LAUNCH_ATTEMPTS in all);
    the process of the last attempt, and what the launches were (for run.json["launch"])."""
    launches = []
    t_start = time.monotonic()
    for attempt in range(1, LAUNCH_ATTEMPTS + 1):
        proc = _launch(
            args,
            engine_env(ranks, session_base=session),
            deck,
            log,
            total,
            job_log,
            pass_fds=(box.lock_fd,) if box.lock_fd is not None else (),
            watch=watch,
        )
        proc.launch_failed = _launch_failed(proc, box.path / "screen.txt")
        if not proc.launch_failed:
            break
        reason = (proc.stderr.strip().splitlines() or [f"exit {proc.returncode}"])[-1][:300]
        launches.append({"attempt": attempt, "exit": proc.returncode, "stderr_tail": proc.stderr[-2000:]})
        _say(
            f"[engine] launch of {deck} failed before the engine started (attempt {attempt} of "
            f"{LAUNCH_ATTEMPTS}, exit {proc.returncode}): {reason}",
            job_log,
        )
        for name in ("screen.txt", log.name):
            (box.path / name).unlink(missing_ok=True)
    launch = {
        "ranks": ranks,
        "attempts": attempt,
        "failed_launches": launches,
        "wall_s": round(time.monotonic() - t_start, 3),
    }
    return proc, launch


def _failed(box, dest, deck, log_name, proc, launch, full, keep_failed, watch) -> None:
    """Raise the error of a run whose engine exited with an error; with ``keep_failed`` a run that
    started is moved to ``dest`` first, its record saying why it failed."""
    work = box.path
    if watch.ran_full:
        raise scratch.disk_full(dest, f"the run of {deck}")
    started = not proc.launch_failed
    what = "failed" if started else f"could not be launched ({launch['attempts']} attempts)"
    message = f"LIGGGHTS {what} on {deck} (exit {proc.returncode}):\n" + _failure_tail(work, log_name, proc.stderr)
    if keep_failed and started:
        (work / SESSION_NOTE).unlink()
        _compress_dumps(work)
        _write_record(work, {**full, "engine_failure": message})
        _move_into_place(box, dest)
        raise EngineFailure(message, dest)
    raise EngineFailure(message)


def _check_whole(work: Path, dest: Path, deck: str, log_name: str, watch: scratch.SpaceWatch) -> None:
    """A run whose engine exited normally is a result only if the disk never ran full under it and
    its log and the text it printed end with a whole line (a full disk does not stop the engine: it
    drops what it cannot write, and a dropped buffer ends a file inside a line). Its dumps are
    checked as they are compressed (:func:`_compress_dumps`)."""
    if watch.ran_full:
        raise scratch.disk_full(dest, f"the run of {deck}")
    broken = {}
    for path in [work / log_name, *sorted(work.glob("*.txt"))]:
        if path.name in ("screen.txt", "command.txt") or not path.is_file() or path.stat().st_size == 0:
            continue
        with open(path, "rb") as fh:
            fh.seek(path.stat().st_size - 1)
            if fh.read(1) != b"\n":
                broken[path.name] = "it ends inside a line"
    if broken:
        raise _incomplete(dest, deck, broken, watch)


def _incomplete(dest: Path, deck: str, broken: dict[str, str], watch: scratch.SpaceWatch) -> Exception:
    """The error for a run whose engine exited normally but whose files are not whole: a full disk
    (:class:`DiskFull`) when the disk ran full or is full now, else an :class:`EngineFailure`."""
    what = "; ".join(f"{name}: {problem}" for name, problem in broken.items())
    try:
        full_now = scratch.free_bytes(dest.parent) < scratch.FULL_BELOW
    except OSError:
        full_now = False
    if watch.ran_full or full_now:
        return scratch.disk_full(dest, f"the run of {deck} ({what})")
    return EngineFailure(f"LIGGGHTS ended on {deck} but its output is not whole ({what}): nothing was kept")
