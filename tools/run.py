#!/usr/bin/env python3
"""Run a Snakemake target of the workflow with an estimate first and progress with the time left.

    .venv/bin/python tools/run.py studies --cores 2        # what `make studies` runs
    .venv/bin/python tools/run.py all --cores 2 -- --forceall   # anything after -- goes to Snakemake

Snakemake prints, before it runs anything, how many jobs of each rule it will run (its "Job stats"
table). This script reads that table and says how many engine runs that is and about how long they
take on this machine: each rule's jobs times the measured seconds one job of that rule takes
(``bench/job_costs.json``, written by this script from a finished run: ``--save-costs``; over it this
machine's own, ``results/.job_costs.json``, updated after every finished run), over the cores. Each
table holds the costs measured on each target apart (``by_target``) beside the latest of any: one
rule can cost very differently in two targets (a fouling ensemble of the mechanism study, with a
tangential spring and spin, takes twice as long as one of the studies), so a target's estimate
takes its own target's measurement first.
While Snakemake runs it prints, at most every ``--every`` seconds, the jobs and runs done and
the time left: the jobs still to run, each at what its rule's jobs took in this run so far (the
measured cost until one has finished), over the cores (over more, on a cluster whose jobs wait in
its queue many at a time: ``Progress.at_once``).

Snakemake's own output goes to ``logs/<target>.snakemake.log``; on a failure its error lines are
printed too. At the end it writes ``logs/<target>.timing.json``: the wall time against the jobs'
summed durations, whose difference is Snakemake's own share (bench/overhead.py sets it beside the
engines' loop times). The exit status is Snakemake's.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import threading
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COSTS = ROOT / "bench" / "job_costs.json"
#: this machine's own measurements, updated after every finished run (read over COSTS)
LOCAL_COSTS = ROOT / "results" / ".job_costs.json"
#: a job of a rule the cost table does not know (analysis jobs take milliseconds to a second)
UNKNOWN_COST = 0.5
#: a job's rule line; indented in a group job's block (on a cluster: rules/ledger.smk's `ledger_bed`)
RULE = re.compile(r"^\s*(?:local)?rule (\w+):$")
JOBID = re.compile(r"^\s+jobid: (\d+)$")
FINISHED = re.compile(r"^Finished jobid: (\d+) \(Rule: (\w+)\)")
STATS_ROW = re.compile(r"^(\w+)\s+(\d+)$")


def minutes(seconds: float) -> str:
    return f"{seconds / 60:.0f} min" if seconds >= 90 else f"{seconds:.0f} s"


def family(rule: str) -> str:
    """The rule a generated ensemble rule (<family>__<ensemble>, rules/common.smk ensembles) belongs to."""
    return rule.split("__", 1)[0]


def is_run(rule: str) -> bool:
    """A rule whose jobs start the engine (the workflow's convention: its name ends in _run)."""
    return family(rule).endswith("_run")


class Progress:
    def __init__(self, target: str, cores: int, costs: dict, every: float, out=sys.stdout):
        self.target, self.cores, self.costs, self.every, self.out = target, cores, costs, every, out
        self.counts: dict[str, int] = {}
        self.started: dict[str, tuple[str, float]] = {}
        self.durations: dict[str, list[float]] = defaultdict(list)
        self.done: dict[str, int] = defaultdict(int)
        self.t0 = time.monotonic()
        self.epoch0 = time.time()
        self.t_first = None
        self.last_report = 0.0
        self._rule = None
        self._in_stats = False

    def cost(self, rule: str) -> float:
        """Seconds one job of ``rule`` takes: its own measurement, else its family's mean, else UNKNOWN_COST."""
        return float(self.costs.get(rule, self.costs.get(family(rule), UNKNOWN_COST)))

    def known(self, rule: str) -> bool:
        return rule in self.costs or family(rule) in self.costs

    def say(self, text: str) -> None:
        print(f"[{self.target}] {text}", file=self.out, flush=True)

    def estimate(self) -> None:
        jobs = sum(self.counts.values())
        runs = sum(n for r, n in self.counts.items() if is_run(r))
        total = sum(n * self.cost(r) for r, n in self.counts.items()) / self.cores
        unknown = sorted({family(r) for r in self.counts if not self.known(r)})
        self.say(
            f"{jobs} jobs to run, {runs} of them start the engine: about {minutes(total)} on {self.cores} "
            f"cores (measured seconds per job: {COSTS.relative_to(ROOT)})"
            + (
                f"; no measured cost for {len(unknown)} rule(s) ({', '.join(unknown[:6])}"
                f"{', ...' if len(unknown) > 6 else ''}), {UNKNOWN_COST} s each assumed"
                if unknown
                else ""
            )
        )

    def line(self, text: str) -> None:
        now = time.monotonic()
        s = text.rstrip("\n")
        if s.startswith("Job stats:"):
            self._in_stats, self.counts = True, {}
            return
        if self._in_stats:
            m = STATS_ROW.match(s.strip())
            if m and m.group(1) == "total":
                self._in_stats = False
                self.estimate()
            elif m and m.group(1) != "job":
                self.counts[m.group(1)] = int(m.group(2))
            return
        m = RULE.match(s)
        if m:
            self._rule = m.group(1)
            return
        m = JOBID.match(s)
        if m and self._rule is not None:
            self.started[m.group(1)] = (self._rule, now)
            self.t_first = self.t_first or now
            self._rule = None
            return
        m = FINISHED.match(s)
        if m:
            jobid, rule = m.groups()
            begun = self.started.pop(jobid, None)
            if begun is not None:
                self.durations[rule].append(now - begun[1])
            self.done[rule] += 1
            if now - self.last_report >= self.every:
                self.report(now)

    def mine(self, rule: str) -> list[float]:
        """This run's durations of ``rule``'s finished jobs, or of its family's."""
        return self.durations.get(rule) or [
            d for r, ds in self.durations.items() if family(r) == family(rule) for d in ds
        ]

    def job_seconds(self) -> float:
        """The finished jobs' durations, summed [s]."""
        return sum(sum(d) for d in self.durations.values())

    def at_once(self, now: float) -> float:
        """How many jobs' durations the time left is divided by: the cores, or more if the jobs
        finished so far overlapped more than the cores allow. On a cluster a job's duration, start
        line to finished line, holds its time in the queue, and the jobs wait there many at a time:
        their summed durations over the time since the first started is how many were in the
        system at once (Little's law), and the jobs left at their mean duration over that many is
        the time they take to go through it."""
        elapsed = now - (self.t_first if self.t_first is not None else self.t0)
        return max(float(self.cores), self.job_seconds() / elapsed) if elapsed > 0 else float(self.cores)

    def left(self, now: float) -> float:
        """Seconds left: each rule's jobs still to run or running at the mean of what its jobs (or its
        family's) took in this run, over how many ran at once (``at_once``), and the rules none of
        whose jobs has finished at the cost table's seconds (a run's own time, no queue in it), over
        the cores."""
        seen = unseen = 0.0
        for r, n in self.counts.items():
            k = max(0, n - self.done.get(r, 0))
            mine = self.mine(r)
            if mine:
                seen += k * sum(mine) / len(mine)
            else:
                unseen += k * self.cost(r)
        return seen / self.at_once(now) + unseen / self.cores

    def report(self, now: float) -> None:
        self.last_report = now
        jobs, done = sum(self.counts.values()), sum(self.done.values())
        runs = sum(n for r, n in self.counts.items() if is_run(r))
        runs_done = sum(n for r, n in self.done.items() if is_run(r))
        left = f", about {minutes(self.left(now))} left" if 0 < done < jobs else ""
        self.say(f"{done} of {jobs} jobs, {runs_done} of {runs} runs done in {minutes(now - self.t0)}{left}")

    def timing(self, now: float) -> dict:
        """The run's wall time against its jobs' summed durations (a job's from its start line to its
        finished line): what of the cores' time the jobs did not fill is Snakemake's own (building the
        DAG, scheduling, starting jobs) or cores left idle."""
        wall = now - self.t0
        job_s = self.job_seconds()
        core_s = wall * self.cores
        return {
            "target": self.target,
            "cores": self.cores,
            "started_epoch_s": round(self.epoch0, 1),
            "wall_s": round(wall, 1),
            "jobs": sum(len(d) for d in self.durations.values()),
            "job_core_s": round(job_s, 1),
            "core_s": round(core_s, 1),
            # a job's duration runs from its start line to its finished line: on a cluster (profile
            # slurm) that holds its time in the queue, so the jobs can add up to more than the cores had
            "snakemake_share": round(1 - job_s / core_s, 4) if core_s and job_s <= core_s else None,
            "job_core_s_by_rule": {r: round(sum(d), 1) for r, d in sorted(self.durations.items())},
        }

    def measured(self) -> dict:
        """Mean wall time of one job of each rule in this run, and of each family of generated rules
        (the estimate's fallback for an ensemble it has not seen) [s]."""
        by_family = defaultdict(list)
        for r, d in self.durations.items():
            if family(r) != r:
                by_family[family(r)] += d
        return {r: round(sum(d) / len(d), 4) for r, d in sorted({**by_family, **self.durations}.items()) if d}


def load_costs(target: str, paths) -> dict:
    """Seconds per job by rule for ``target``'s estimate: the latest measurement of each rule on any
    target, over it ``target``'s own (``by_target``), from each table of ``paths`` in turn."""
    tables = [json.loads(Path(p).read_text()) for p in paths if Path(p).exists()]
    costs = {}
    for t in tables:
        costs.update(t["seconds_per_job"])
    for t in tables:
        costs.update(t.get("by_target", {}).get(target, {}))
    return costs


def write_costs(path: Path, target: str, measured: dict, what: str, **extra) -> None:
    """Merge one finished run's ``measured`` seconds per job into the cost table ``path``: as the
    latest of any target (``seconds_per_job``) and as ``target``'s own (``by_target``)."""
    old = json.loads(path.read_text()) if path.exists() else {}
    latest = {**old.get("seconds_per_job", {}), **measured}
    by_target = {**old.get("by_target", {})}
    by_target[target] = dict(sorted({**by_target.get(target, {}), **measured}.items()))
    table = {
        "what": what,
        **({k: v for k, v in old.items() if k not in ("what", "seconds_per_job", "by_target")}),
        **extra,
        "seconds_per_job": dict(sorted(latest.items())),
        "by_target": dict(sorted(by_target.items())),
    }
    path.write_text(json.dumps(table, indent=1) + "\n")


def parse(argv) -> argparse.Namespace:
    """The tool's own arguments, and everything after ``--`` as Snakemake's (split off before argparse,
    which would otherwise match the empty Snakemake list right after the target and refuse the rest)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    cut = argv.index("--") if "--" in argv else len(argv)
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("target", help="Snakemake target (a rule such as all or studies, or a file)")
    ap.add_argument("--cores", type=int, default=os.cpu_count())
    ap.add_argument("--every", type=float, default=30.0, help="seconds between progress lines")
    ap.add_argument(
        "--save-costs",
        action="store_true",
        help=f"write this run's measured seconds per job into {COSTS.relative_to(ROOT)}",
    )
    a = ap.parse_args(argv[:cut])
    a.snakemake_args = argv[cut + 1 :]
    return a


# long: the command's steps in order: the run with its progress ticker, the timing record, the costs kept
def main(argv=None) -> int:
    a = parse(argv)
    costs = load_costs(Path(a.target).name, (COSTS, LOCAL_COSTS))
    log = ROOT / "logs" / f"{Path(a.target).name}.snakemake.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "snakemake", a.target, "--cores", str(a.cores), *a.snakemake_args]
    p = Progress(a.target, a.cores, costs, a.every)
    p.say(f"snakemake {a.target} on {a.cores} cores; Snakemake's own output: {log.relative_to(ROOT)}")
    errors = []
    with open(log, "w") as fh:
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1)
        lock = threading.Lock()

        def tick():  # a progress line while long jobs run and none finishes
            while proc.poll() is None:
                time.sleep(a.every / 3)
                now = time.monotonic()
                with lock:
                    if p.counts and now - p.last_report >= a.every:
                        p.report(now)

        threading.Thread(target=tick, daemon=True).start()
        for text in proc.stdout:
            fh.write(text)
            fh.flush()
            with lock:
                p.line(text)
            if text.startswith(("Error", "RuleException", "WorkflowError", "InputError", "MissingInput")) or errors:
                errors.append(text.rstrip("\n"))
        rc = proc.wait()
    p.report(time.monotonic())
    if rc != 0:
        p.say(f"Snakemake failed (exit {rc}); its messages:")
        print("\n".join(errors[-60:]) or "".join(log.read_text().splitlines(True)[-40:]), file=sys.stderr)
        return rc
    if not p.counts:
        p.say("nothing to be done: every output is up to date")
    timing = p.timing(time.monotonic())
    (log.parent / f"{Path(a.target).name}.timing.json").write_text(json.dumps(timing, indent=1) + "\n")
    if timing["jobs"]:
        share = timing["snakemake_share"]
        p.say(
            f"{timing['jobs']} jobs took {timing['job_core_s']:.0f} core-s of the {timing['core_s']:.0f} the "
            f"{a.cores} cores had in {minutes(timing['wall_s'])}: "
            + (
                f"Snakemake's own share (DAG, scheduling, job start, idle cores) {100 * share:.1f} %"
                if share is not None
                else "more than the cores had, so the jobs' times hold waiting (a cluster's queue): no share"
            )
            + f" ({(log.parent / (Path(a.target).name + '.timing.json')).relative_to(ROOT)})"
        )
    if p.durations:
        LOCAL_COSTS.parent.mkdir(parents=True, exist_ok=True)
        write_costs(LOCAL_COSTS, Path(a.target).name, p.measured(), "this machine's seconds per job (tools/run.py)")
    if a.save_costs and p.durations:
        write_costs(
            COSTS,
            Path(a.target).name,
            p.measured(),
            "mean wall time of one job of each rule on this machine [s] (tools/run.py --save-costs)",
            measured_by=f"tools/run.py {a.target} --cores {a.cores} --save-costs",
        )
        p.say(f"wrote {COSTS.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
