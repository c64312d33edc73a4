"""Where a run works before it is a result: scratch directories beside their destination, each locked
by its run for as long as the run lives, and the checks that a finished run's files are whole.

A run works in ``.<dest name>.tmp-XXXXXXXX`` beside its destination and is renamed into place only when
it finished (:func:`liggghts_inputs.engine.launch.run_deck`). A run that was killed with SIGKILL leaves its
scratch directory behind; :func:`sweep` removes such directories, and only those: every run holds an
exclusive ``flock`` on the file ``run.lock`` in its scratch directory from the moment the directory
exists to the moment it is gone, and the engine process inherits that lock, so an engine that outlives
its Python parent still keeps its directory. A directory whose lock can be taken belongs to a dead run.
Two workflows in one checkout, or on one shared results tree, therefore never remove each other's live
runs. On a filesystem without ``flock`` (some cluster filesystems mounted without it) the lock file's
host and process id decide instead: a run on this host is live while its process is; a run on another
host is never removed by the sweep.

A full disk does not stop LIGGGHTS: it drops what it cannot write and carries on. A run is therefore
only a result when its log ends with the engine's closing line, every dump holds the lines its
snapshot headers call for (:func:`check_dump`), and the disk under it never ran full while it ran
(:class:`SpaceWatch`); otherwise :class:`DiskFull` names the path and the free space.
"""

from __future__ import annotations

import errno
import fcntl
import os
import re
import shutil
import socket
import tempfile
import time
from pathlib import Path

#: the tag in the name of every scratch directory (``.<dest name>.tmp-XXXXXXXX``)
SCRATCH_TAG = ".tmp-"
#: the file in a scratch directory whose lock its run holds for its lifetime
LOCK_NAME = "run.lock"
#: the file in a scratch directory that names the run's private OpenMPI session directory
SESSION_NOTE = "ompi_session_dir.txt"
#: the prefix of those session directories (in the system's temp)
SESSION_PREFIX = "bed-impact-ompi-"
#: a scratch directory without its lock file is a run between mkdtemp and its lock for this long [s];
#: older, it is one killed in that instant (or one made before runs were locked)
UNLOCKED_GRACE_S = 60.0
#: the free space [bytes] below which a disk counts as full while a run writes to it
FULL_BELOW = 64 * 1024
#: the error numbers of a full disk or quota
FULL_ERRNOS = (errno.ENOSPC, errno.EDQUOT)


#: the environment variable naming the file a workflow's jobs record their DiskFull errors in
#: (the Snakefile sets it; its jobs run in processes of their own and inherit it)
DISK_FULL_RECORD = "BED_IMPACT_DISK_FULL_RECORD"


class DiskFull(RuntimeError):
    """The disk under a run ran full: nothing of the run was kept, and a rerun after freeing space
    is safe. Each one is recorded in the file :data:`DISK_FULL_RECORD` names, for the workflow's
    closing note (:func:`full_disk_note`): Snakemake writes a job's error into the workflow's log
    only after its ``onerror`` has run."""

    def __init__(self, message: str):
        super().__init__(message)
        record = os.environ.get(DISK_FULL_RECORD)
        if record:
            try:
                with open(record, "a") as fh:  # (a line is small: it fits where nothing else does)
                    fh.write(message.replace("\n", " ") + "\n")
            except OSError:
                pass


def free_bytes(path: Path) -> int:
    """The bytes this process may still write on the filesystem that holds ``path`` (root may use
    the blocks reserved for it)."""
    st = os.statvfs(path)
    blocks = st.f_bfree if os.geteuid() == 0 else st.f_bavail
    return blocks * st.f_frsize


def disk_full(path: Path, what: str, cause: BaseException | None = None) -> DiskFull:
    """The :class:`DiskFull` error for a run at ``path``: what could not be written, and how much
    space is left there."""
    path = Path(path)
    probe = next((p for p in (path, *path.parents) if p.exists()), Path("/"))
    try:
        left = f"{free_bytes(probe) / 1e6:.3g} MB free"
    except OSError:
        left = "free space unknown"
    reason = f" ({cause.strerror})" if isinstance(cause, OSError) and cause.strerror else ""
    return DiskFull(
        f"no space left for {what} at {path}{reason}: the filesystem that holds {probe} has {left}. "
        "Nothing of this run was kept and every finished result is intact: free some space there "
        "(or put results/ on a larger disk) and run the same command again."
    )


def is_full_error(exc: BaseException) -> bool:
    return isinstance(exc, OSError) and exc.errno in FULL_ERRNOS


class Scratch:
    """A fresh scratch directory beside ``dest``, locked by this process until :meth:`close`.

    ``lock_fd`` is the descriptor that holds the lock (pass it to the engine process with
    ``pass_fds`` so that the lock lives as long as the engine does); None where the filesystem has
    no ``flock``. The directory is as readable as the user's umask says (mkdtemp alone makes it 0700,
    which a shared cluster filesystem's group could not read)."""

    def __init__(self, dest: Path):
        dest = Path(dest)
        while True:
            path = Path(tempfile.mkdtemp(prefix=f".{dest.name}{SCRATCH_TAG}", dir=dest.parent))
            fd = os.open(path / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX)  # a sweep holds it only while it removes a dead run
                locked = True
            except OSError:
                locked = False  # no flock here: the host and process id below decide
            try:
                same = os.path.samestat(os.fstat(fd), os.stat(path / LOCK_NAME))
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)  # a sweep took the directory for a dead one before the lock: make another
        os.write(fd, f"{socket.gethostname()} {os.getpid()}\n".encode())
        path.chmod(0o777 & ~_umask())
        self.path = path
        self.lock_fd = fd if locked else None
        self._fd = fd

    def close(self) -> None:
        """Remove the scratch directory if it is still there, then release the lock."""
        if self.path.exists():
            remove(self.path)
        if self._fd is not None:
            os.close(self._fd)
            self._fd = self.lock_fd = None

    def __enter__(self) -> Scratch:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _umask() -> int:
    """The process's umask, read without changing it (Linux reports it in /proc; elsewhere it is set
    and restored, which other threads could see for an instant)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except OSError:
        pass
    mask = os.umask(0o077)
    os.umask(mask)
    return mask


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _owner_alive(lock: Path) -> bool:
    """Without ``flock``: the run in the lock file is live unless it ran on this host and its process
    is gone."""
    try:
        host, pid = lock.read_text().split()[:2]
        pid = int(pid)
    except (OSError, ValueError):
        return True  # cannot tell: keep it
    return host != socket.gethostname() or _pid_alive(pid)


def remove_if_dead(path: Path) -> bool:
    """Remove the scratch directory ``path`` if its run is dead (its lock can be taken); True if it
    was removed."""
    lock = path / LOCK_NAME
    try:
        fd = os.open(lock, os.O_RDWR)
    except FileNotFoundError:
        try:
            age = time.time() - path.stat().st_mtime
        except FileNotFoundError:
            return False
        if age < UNLOCKED_GRACE_S:
            return False  # a run between its mkdtemp and its lock
        remove(path)
        return True
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False  # its run is live
        except OSError:
            if _owner_alive(lock):
                return False
        remove(path)  # holding the lock, so that no other sweep races for it
        return True
    finally:
        os.close(fd)


def remove(path: Path) -> None:
    """A scratch directory, and the private OpenMPI session directory it names."""
    note = Path(path) / SESSION_NOTE
    try:
        session = Path(note.read_text().strip())
    except OSError:
        session = None
    if session is not None and session.name.startswith(SESSION_PREFIX):
        shutil.rmtree(session, ignore_errors=True)
    shutil.rmtree(path, ignore_errors=True)


def sweep(root: Path) -> list[Path]:
    """Remove the scratch directories of dead runs under ``root`` (runs that were killed with SIGKILL
    had no chance to clean up); the directories of live runs, of this workflow or any other, are
    left alone. Returns what it removed."""
    root = Path(root)
    if not root.is_dir():
        return []
    return [
        path
        for path in sorted(root.rglob(f".*{SCRATCH_TAG}*"))
        if path.is_dir() and not path.is_symlink() and remove_if_dead(path)
    ]


def sweep_of(dest: Path) -> list[Path]:
    """Remove the scratch directories dead runs of ``dest`` left beside it."""
    dest = Path(dest)
    return [p for p in sorted(dest.parent.glob(f".{dest.name}{SCRATCH_TAG}*")) if p.is_dir() and remove_if_dead(p)]


class SpaceWatch:
    """Whether the disk under a running run ran full: :meth:`check` samples the free space (the
    launcher calls it twice a second while the engine runs)."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.lowest = None

    def check(self) -> None:
        try:
            free = free_bytes(self.path)
        except OSError:
            return
        self.lowest = free if self.lowest is None else min(self.lowest, free)

    @property
    def ran_full(self) -> bool:
        return self.lowest is not None and self.lowest < FULL_BELOW


#: a snapshot header of a LIGGGHTS text dump (``dump custom`` and ``dump local``) and its count line
_COUNT_HEADER = re.compile(rb"ITEM: NUMBER OF (?:ATOMS|ENTRIES)\n")
#: the lines of a snapshot besides its N atom or entry lines: TIMESTEP and its value, the count's
#: header and value, BOX BOUNDS and its three lines, the ATOMS (or ENTRIES) column line
_SNAPSHOT_LINES = 9


class DumpCheck:
    """The line count of a LIGGGHTS text dump against what its snapshot headers call for, fed in
    chunks as the dump is read (:meth:`feed`); a dump that lost a write (a full disk) fails it."""

    def __init__(self):
        self.lines = 0
        self.expected = 0
        self._carry = b""
        self._pending = False

    def feed(self, data: bytes) -> None:
        buf = self._carry + data
        cut = buf.rfind(b"\n") + 1
        block, self._carry = buf[:cut], buf[cut:]
        if not block:
            return
        self.lines += block.count(b"\n")
        if self._pending:  # the count line of a header that ended the last block
            self.expected += _SNAPSHOT_LINES + _count(block[: block.index(b"\n")])
            self._pending = False
        for m in _COUNT_HEADER.finditer(block):
            if not (m.start() == 0 or block[m.start() - 1 : m.start()] == b"\n"):
                continue
            end = block.find(b"\n", m.end())
            if end < 0:
                self._pending = True
            else:
                self.expected += _SNAPSHOT_LINES + _count(block[m.end() : end])

    def problem(self) -> str | None:
        """What is wrong with the dump fed so far, or None if it is whole."""
        if self._carry:
            return "it ends inside a line"
        if self._pending:
            return "it ends after a snapshot header"
        if self.lines != self.expected:
            return f"it holds {self.lines} lines where its snapshot headers call for {self.expected}"
        return None


def _count(line: bytes) -> int:
    try:
        return int(line)
    except ValueError:
        return -(10**12)  # a count line that is not a number: the totals cannot match


def check_dump(path: Path) -> str | None:
    """What is wrong with the text dump at ``path`` (see :class:`DumpCheck`), or None."""
    check = DumpCheck()
    with open(path, "rb") as f:
        for data in iter(lambda: f.read(1 << 20), b""):
            check.feed(data)
    return check.problem()


def full_disk_note(workflow_log, root: Path) -> str | None:
    """What a workflow that failed says when a disk ran full during it (its log holds a
    :class:`DiskFull` or an ENOSPC error, or its jobs recorded a DiskFull): where, how much is free
    now, and that a rerun is safe. ``workflow_log`` is the log's path or, as Snakemake 9's
    ``onerror`` gives it, a list of paths.
    None when no job failed for want of space."""
    logs = [workflow_log] if isinstance(workflow_log, (str, Path)) else list(workflow_log or [])
    logs += [os.environ[DISK_FULL_RECORD]] if os.environ.get(DISK_FULL_RECORD) else []
    text = ""
    for log in logs:
        try:
            text += Path(log).read_text(errors="replace")
        except OSError:
            continue
    if "No space left on device" not in text and "no space left for" not in text and "Disk quota" not in text:
        return None
    root = Path(root).resolve()
    try:
        left = f"{free_bytes(root) / 1e6:.3g} MB free there now"
    except OSError:
        left = "its free space unknown"
    return (
        f"The disk that holds {root} ran full during this workflow ({left}); the jobs that failed for "
        "it kept nothing, and every finished result is intact. Free some space (or put results/ on a "
        "larger disk) and run the same command again: it reruns only what is missing."
    )
