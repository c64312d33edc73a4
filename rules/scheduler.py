"""One pending re-evaluation of Snakemake's job scheduler at a time (installed by rules/common.smk).

Snakemake 9's local scheduler (``snakemake/scheduling/job_scheduler.py``) waits on a semaphore that
each finished job releases once. With a job rate limiter, which ``--max-jobs-per-timespan``'s default
of 100 jobs a second always sets, every pass of its loop ends by starting a ``threading.Timer`` that
releases the semaphore again after the timespan (``_schedule_reevalutation``). Every pass is started
by one release and starts one timer, so every job that has finished keeps a chain of passes going,
one a second, to the end of the workflow: after 340 of ``make studies``' jobs about 130 timers were
pending, so about 130 passes a second, each choosing among the ready jobs and re-reading their input
sizes, and the Snakemake process's main thread was busy four fifths of the time on one of the two
cores the engines run on (bench/README.md).

:func:`install` replaces ``_schedule_reevalutation`` by one that starts a timer only if none is
pending that fires as early: the re-evaluation the rate limiter asks for still comes, once a second
while jobs wait, and a job's finish still wakes the loop at once. The timers are daemon threads, so
the process no longer waits for the last one to fire when the workflow has finished. The order in
which jobs start may change; no run depends on it (every run is seeded and independent).
"""

from __future__ import annotations

import threading
import time
import warnings

_LOCK = threading.Lock()


def _schedule_reevaluation(self, delay) -> None:
    """Release the scheduler's semaphore after ``delay`` seconds, unless a pending timer does so
    no later (its due time: ``self._reevaluation_due``)."""
    due = time.monotonic() + delay
    with _LOCK:
        pending = getattr(self, "_reevaluation_due", None)
        if pending is not None and pending <= due:
            return
        self._reevaluation_due = due

    def fire():
        with _LOCK:
            if self._reevaluation_due == due:
                self._reevaluation_due = None
        self._open_jobs.release()

    timer = threading.Timer(delay, fire)
    timer.daemon = True
    timer.start()


def install(scheduler_class=None) -> bool:
    """Put :func:`_schedule_reevaluation` in place of ``scheduler_class``'s (Snakemake's
    ``JobScheduler`` unless given). Returns False, with a warning, if that class has no such
    method (another Snakemake than requirements.txt's: the workflow then runs as it is, only with
    the scheduler's own cost)."""
    if scheduler_class is None:
        from snakemake.scheduling.job_scheduler import JobScheduler as scheduler_class
    if not callable(getattr(scheduler_class, "_schedule_reevalutation", None)):
        warnings.warn(
            f"rules/scheduler.py: {scheduler_class.__module__}.{scheduler_class.__name__} has no "
            "_schedule_reevalutation (a Snakemake other than requirements.txt's): its scheduler is left as it is",
            stacklevel=2,
        )
        return False
    scheduler_class._schedule_reevalutation = _schedule_reevaluation
    return True
