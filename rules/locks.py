"""Snakemake's locks of a killed workflow, removed by the next one; one workflow's end removes only its
own locks (installed by rules/common.smk).

Snakemake locks the files a workflow will read and write (``.snakemake/locks/N.input.lock`` and
``N.output.lock``: the paths, one a line) and, in Snakemake 9, checks them against those of a new
workflow, so that two workflows in one directory run side by side only when they touch different
files. Two defects make that unsafe or unrecoverable:

- A workflow killed with SIGKILL (or whose machine went down) leaves its lock files, and every later
  workflow that touches one of those files stops with "Directory cannot be locked" until someone runs
  ``snakemake --unlock``. As soon as Snakemake has written a workflow's lock files, :func:`register`
  writes ``.snakemake/bed-impact-owners/<host>-<pid>.json`` naming them (with their inode and
  modification time) and holds an exclusive ``flock`` on it until the workflow removes its locks or
  its process dies; :func:`clear_stale` (when the Snakefile is parsed, before Snakemake checks the locks)
  removes the lock files of every registered owner whose ``flock`` can be taken, that is, which is
  dead, and only the files that are still the ones it wrote.
- A workflow that ends removes the whole ``.snakemake/locks`` directory
  (``FilePersistence._delete_locks``: ``shutil.rmtree(self._lockdir)``), the locks of another workflow
  still running in the same directory with it, which a third workflow could then overlap.
  :func:`install` replaces it by one that removes this workflow's own lock files and the directory only
  when it is empty (``snakemake --unlock`` still removes every lock file).
  ``tests/test_concurrency.py`` fails when the pinned Snakemake no longer has the defect, so that the
  replacement goes with it.

And when a workflow's files overlap a live one's, Snakemake refuses it with a message that suggests
``--unlock``, which would take the live workflow's locks: :func:`overlap_note` says instead which
workflow is running and to wait for it.
"""

from __future__ import annotations

import fcntl
import json
import os
import socket
import sys
import warnings
from pathlib import Path

#: where the registered owners are, under the working directory's .snakemake/
OWNERS = "bed-impact-owners"
#: this process's registration: the open file whose flock says it is alive
_HELD: dict[str, int] = {}


def _stamp(path: Path) -> list[int]:
    st = path.stat()
    return [st.st_ino, st.st_mtime_ns]


def register(persistence) -> Path | None:
    """Register the workflow whose ``persistence`` (Snakemake's ``FilePersistence``) holds the lock
    files it names; returns the registration, or None when it holds none."""
    locks = [Path(p) for p in persistence._lockfile.values()]
    locks = [p for p in locks if p.exists()]
    if not locks:
        return None
    owners = Path(persistence.path) / OWNERS
    owners.mkdir(parents=True, exist_ok=True)
    path = owners / f"{socket.gethostname()}-{os.getpid()}.json"
    fd = _HELD.get(str(path))
    if fd is None:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            return None  # no flock on this filesystem: Snakemake's own behaviour (--unlock) stands
        _HELD[str(path)] = fd  # held until the locks go or the process exits: the flock goes with it
    record = {"host": socket.gethostname(), "pid": os.getpid(), "locks": {str(p.resolve()): _stamp(p) for p in locks}}
    os.ftruncate(fd, 0)
    os.pwrite(fd, (json.dumps(record, indent=1, sort_keys=True) + "\n").encode(), 0)
    return path


def _others(state_dir: Path):
    """Each registration of another workflow in this working directory: (its path, its record, and
    whether it is alive, i.e. its flock is held). A dead one's flock is held by the caller while it
    works on the entry (the loop's next step releases it)."""
    owners = Path(state_dir) / OWNERS
    for reg in sorted(owners.glob("*.json")) if owners.is_dir() else []:
        if str(reg) in _HELD:
            continue
        try:
            fd = os.open(reg, os.O_RDWR)
        except FileNotFoundError:
            continue
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                alive = False
            except OSError:
                alive = True  # its workflow is alive (or the filesystem cannot tell)
            try:
                record = json.loads(reg.read_text())
            except (OSError, ValueError):
                record = {"locks": {}}
            yield reg, record, alive
        finally:
            os.close(fd)


def clear_stale(state_dir: Path = Path(".snakemake")) -> list[Path]:
    """Remove the lock files of registered workflows that are dead; returns the lock files removed."""
    removed = []
    for reg, record, alive in _others(state_dir):
        if alive:
            continue  # leave it
        for lock, stamp in record.get("locks", {}).items():
            lock = Path(lock)
            try:
                if _stamp(lock) == stamp:  # still the file the dead workflow wrote
                    lock.unlink()
                    removed.append(lock)
            except FileNotFoundError:
                pass
        reg.unlink(missing_ok=True)
    return removed


def live_owners(state_dir: Path = Path(".snakemake")) -> list[dict]:
    """The other workflows registered in this working directory that are alive: their host, process
    id and the lock files they hold."""
    return [record for _, record, alive in _others(state_dir) if alive]


def overlap_note(state_dir: Path = Path(".snakemake")) -> str | None:
    """What to tell a user whose workflow Snakemake refuses to lock while another one is alive
    (Snakemake's own message suggests --unlock, which would take a live workflow's locks)."""
    live = live_owners(state_dir)
    if not live:
        return None
    who = ", ".join(f"process {o.get('pid')} on {o.get('host')}" for o in live)
    return (
        f"Another workflow is running in this directory ({who}) and will write some of the files this "
        "one needs: wait for it to end, or give this one targets whose outputs it does not touch. "
        "Do not use --unlock while it runs."
    )


def _locked(self) -> bool:
    """Snakemake's check that another workflow's locks overlap this one's, with :func:`overlap_note`."""
    locked = _SNAKEMAKE_LOCKED.fget(self)
    if locked and (note := overlap_note(Path(self.path))):
        print(note, file=sys.stderr)
    return locked


def unregister(persistence) -> None:
    """The workflow's registration goes with its locks."""
    path = Path(persistence.path) / OWNERS / f"{socket.gethostname()}-{os.getpid()}.json"
    fd = _HELD.pop(str(path), None)
    path.unlink(missing_ok=True)
    if fd is not None:
        os.close(fd)


def _write_locks(self, lock_type: str, keys) -> None:
    """Snakemake's own, then this workflow's lock files registered (:func:`register`)."""
    _SNAKEMAKE_WRITE_LOCKS(self, lock_type, keys)
    register(self)


def _delete_locks(self) -> None:
    """This workflow's lock files, and the lock directory only if no other workflow's are in it."""
    unregister(self)
    for lockfile in self._lockfile.values():
        try:
            os.remove(lockfile)
        except FileNotFoundError:
            pass
    self._lockfile.clear()
    try:
        os.rmdir(self._lockdir)
    except OSError:
        pass  # another workflow's locks are there (or it is gone already)


def _cleanup_locks(self) -> None:
    """``snakemake --unlock``: every lock file, as Snakemake removes them."""
    _SNAKEMAKE_DELETE_LOCKS(self)


_SNAKEMAKE_WRITE_LOCKS = _SNAKEMAKE_DELETE_LOCKS = _SNAKEMAKE_LOCKED = None


def install(persistence_class=None) -> bool:
    """Register every workflow's lock files (:func:`_write_locks`) and let it remove only its own
    (:func:`_delete_locks`), in ``persistence_class`` (Snakemake's ``FilePersistence`` unless given).
    Returns False, with a warning, for a Snakemake whose persistence has not the methods patched."""
    global _SNAKEMAKE_WRITE_LOCKS, _SNAKEMAKE_DELETE_LOCKS, _SNAKEMAKE_LOCKED
    if persistence_class is None:
        from snakemake.persistence.file import FilePersistence as persistence_class
    if not all(callable(getattr(persistence_class, n, None)) for n in ("_write_locks", "_delete_locks")):
        warnings.warn(
            f"rules/locks.py: {persistence_class.__name__} has no _write_locks or _delete_locks (a Snakemake "
            "other than requirements.txt's): a killed workflow's locks need `snakemake --unlock`",
            stacklevel=2,
        )
        return False
    if persistence_class._write_locks is not _write_locks:
        _SNAKEMAKE_WRITE_LOCKS = persistence_class._write_locks
        _SNAKEMAKE_DELETE_LOCKS = persistence_class._delete_locks
        persistence_class._write_locks = _write_locks
        persistence_class._delete_locks = _delete_locks
        persistence_class.cleanup_locks = _cleanup_locks  # (--unlock still removes them all)
        if isinstance(getattr(persistence_class, "locked", None), property):
            _SNAKEMAKE_LOCKED = persistence_class.locked
            persistence_class.locked = property(_locked)
    return True
