"""rules/scheduler.py: Snakemake's scheduler keeps one pending re-evaluation, not one per finished job."""

import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from rules import scheduler


class _Scheduler:
    """What the re-evaluation touches of Snakemake's JobScheduler: its semaphore."""

    def __init__(self):
        self._open_jobs = threading.Semaphore(0)

    def _schedule_reevalutation(self, delay):  # the method install() replaces
        raise AssertionError("not replaced")


@pytest.fixture
def sched():
    """A stand-in scheduler whose class has the fix installed."""
    assert scheduler.install(_Scheduler)
    return _Scheduler()


def _permits(sem: threading.Semaphore) -> int:
    n = 0
    while sem.acquire(blocking=False):
        n += 1
    return n


def test_snakemake_scheduler_is_patched():
    # requirements.txt's Snakemake has the method the workflow replaces (rules/common.smk installs it)
    from snakemake.scheduling.job_scheduler import JobScheduler

    assert callable(getattr(JobScheduler, "_schedule_reevalutation", None))
    assert scheduler.install(JobScheduler)
    assert JobScheduler._schedule_reevalutation is scheduler._schedule_reevaluation


def test_many_passes_leave_one_pending_timer(sched):
    # Snakemake's own version starts a timer at every pass of its loop: 50 passes would leave 50
    # releases, and so 50 passes a second from then on; coalesced, one release comes
    before = threading.active_count()
    for _ in range(50):
        sched._schedule_reevalutation(0.2)
    assert threading.active_count() - before <= 1
    time.sleep(0.5)
    assert _permits(sched._open_jobs) == 1
    # once it has fired, the next pass starts a new one (the rate limiter's re-check still comes)
    sched._schedule_reevalutation(0.05)
    time.sleep(0.3)
    assert _permits(sched._open_jobs) == 1


def test_an_earlier_reevaluation_is_not_held_back_by_a_later_one(sched):
    # the queue-input wait asks for 10 s, the rate limiter for 1 s: the earlier one still fires
    sched._schedule_reevalutation(30.0)
    sched._schedule_reevalutation(0.05)
    time.sleep(0.3)
    assert _permits(sched._open_jobs) == 1


def test_timers_do_not_hold_the_process_at_exit(sched):
    sched._schedule_reevalutation(30.0)
    assert all(t.daemon for t in threading.enumerate() if isinstance(t, threading.Timer))


def test_a_snakemake_without_the_method_is_left_alone(recwarn):
    class Other:
        pass

    assert not scheduler.install(Other)
    assert "left as it is" in str(recwarn.pop(UserWarning).message)


@pytest.mark.workflow
def test_the_workflow_installs_the_fix():
    # parsing the Snakefile (rules/common.smk) replaces the method in that Snakemake process
    code = (
        "from snakemake.cli import main\n"
        "from snakemake.scheduling.job_scheduler import JobScheduler\n"
        "try:\n    main(['--list-rules', '--quiet'])\nexcept SystemExit:\n    pass\n"
        "print('patched by', JobScheduler._schedule_reevalutation.__module__)\n"
    )
    root = Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True, timeout=120)
    assert "patched by rules.scheduler" in out.stdout, out.stdout[-2000:] + out.stderr[-2000:]
