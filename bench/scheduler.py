#!/usr/bin/env python3
"""Snakemake's scheduler with and without rules/scheduler.py, on a workflow of many short CPU-bound
jobs (as the gap ledger's runs are).

    .venv/bin/python bench/scheduler.py                 # 400 jobs of 0.3 s, 2 cores, ABAB
    .venv/bin/python bench/scheduler.py --jobs 800 --work 0.2

Each job is a process that spins for ``--work`` seconds of CPU (the engines are processes too). The
same workflow runs with Snakemake as installed (A) and with the workflow's fix installed in its
Snakefile (B), alternately, in fresh directories, with the project's own profile (greedy scheduler,
``scheduler-subsample``, threads). For each run: the wall time, the CPU time of the Snakemake process
itself (not its jobs; /proc/<pid>/stat, sampled until it exits), the most threads it held, and the
jobs' CPU time (the children's). The wall time the jobs' CPU time over the cores would take is
the floor; what is above it is the scheduler's own cost and the cores it took from the jobs.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

SNAKEFILE = """
import sys
{fix}
N = {jobs}

rule all:
    input: expand("out/{{i}}.txt", i=range(N))

rule burn:
    output: "out/{{i}}.txt"
    shell: "{python} -c '{burn}' && touch {{output}}"
"""

# a job: spin for `work` seconds of CPU (the shell gets the newlines from the Snakefile's string)
BURN = "import time\\nt = time.process_time() + {work}\\nwhile time.process_time() < t: pass"
FIX = f"sys.path.insert(0, {str(ROOT)!r})\nfrom rules.scheduler import install\ninstall()"


def _own_cpu(pid: int) -> float | None:
    """utime + stime of the process itself [s] (fields 14 and 15 of /proc/<pid>/stat)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (FileNotFoundError, ProcessLookupError):
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _threads(pid: int) -> int | None:
    try:
        return len(os.listdir(f"/proc/{pid}/task"))
    except FileNotFoundError:
        return None


def run_once(fixed: bool, jobs: int, work: float, cores: int) -> dict:
    work_dir = Path(tempfile.mkdtemp(prefix="bench-scheduler-"))
    try:
        (work_dir / "Snakefile").write_text(
            SNAKEFILE.format(fix=FIX if fixed else "", jobs=jobs, burn=BURN.format(work=work), python=sys.executable)
        )
        cmd = [
            sys.executable,
            "-m",
            "snakemake",
            "--cores",
            str(cores),
            "--workflow-profile",
            str(ROOT / "profiles" / "default"),
            "--quiet",
            "all",
        ]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.monotonic()
        proc = subprocess.Popen(cmd, cwd=work_dir, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        cpu, peak = 0.0, 0
        while proc.poll() is None:
            c, n = _own_cpu(proc.pid), _threads(proc.pid)
            if c is not None:
                cpu, peak = c, max(peak, n or 0)
            time.sleep(0.25)
        wall = time.monotonic() - t0
        err = proc.stderr.read()
        if proc.returncode != 0:
            raise SystemExit(f"bench/scheduler.py: snakemake failed ({proc.returncode}):\n{err[-2000:]}")
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        children = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        done = len(list((work_dir / "out").iterdir()))
        if done != jobs:
            raise SystemExit(f"bench/scheduler.py: {done} of {jobs} outputs written")
        return {
            "fixed": fixed,
            "wall_s": round(wall, 2),
            "snakemake_cpu_s": round(cpu, 2),
            "snakemake_threads_peak": peak,
            "all_cpu_s": round(children, 2),
            "floor_s": round((children - cpu) / cores, 2),
        }
    finally:
        shutil.rmtree(work_dir, ignore_errors=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--jobs", type=int, default=400)
    ap.add_argument("--work", type=float, default=0.3, help="CPU seconds of each job")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=2, help="A then B, this many times")
    ap.add_argument("--json", type=Path, help="write the runs here too")
    a = ap.parse_args(argv)
    if a.jobs < 1 or a.work <= 0 or a.cores < 1 or a.rounds < 1:
        raise SystemExit("bench/scheduler.py: --jobs, --work, --cores and --rounds must be positive")
    runs = []
    for _ in range(a.rounds):
        for fixed in (False, True):
            r = run_once(fixed, a.jobs, a.work, a.cores)
            runs.append(r)
            print(
                f"{'with the fix' if fixed else 'as installed'}: {a.jobs} jobs of {a.work} s on {a.cores} cores "
                f"in {r['wall_s']} s (the jobs' CPU over the cores {r['floor_s']} s); Snakemake's own CPU "
                f"{r['snakemake_cpu_s']} s, {r['snakemake_threads_peak']} threads at most",
                flush=True,
            )
    if a.json:
        record = {"jobs": a.jobs, "work_s": a.work, "cores": a.cores, "runs": runs}
        a.json.write_text(json.dumps(record, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
