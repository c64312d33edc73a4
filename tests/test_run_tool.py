"""tools/run.py, the estimate and the progress of `make figures` and `make studies`: read from
Snakemake's own lines, no engine."""

import io

import pytest

from tools import run

STATS = """Job stats:
job                          count
-------------------------  -------
ledger_impacts_run__ref         10
ledger_impacts__ref             10
studies                          1
total                           21
"""


def _progress(costs):
    p = run.Progress("studies", 2, costs, every=1e9, out=io.StringIO())
    for line in STATS.splitlines(True):
        p.line(line)
    return p


def test_the_estimate_is_the_jobs_times_their_measured_cost_over_the_cores():
    p = _progress({"ledger_impacts_run": 30.0, "ledger_impacts": 1.0})
    assert p.counts == {"ledger_impacts_run__ref": 10, "ledger_impacts__ref": 10, "studies": 1}
    said = p.out.getvalue()
    # (10 x 30 s + 10 x 1 s + 1 x 0.5 s, an unknown rule) / 2 cores = 155 s
    assert "21 jobs to run, 10 of them start the engine: about 3 min on 2 cores" in said, said


def test_the_time_left_follows_what_this_run_measured():
    """Once a rule's job has finished, the rest of its jobs are counted at what it took here, not at
    the table's cost: 8 engine jobs left at 60 s, 10 analyses at 1 s, 1 at 0.5 s, over 2 cores."""
    p = _progress({"ledger_impacts_run": 30.0, "ledger_impacts": 1.0})
    for jobid in ("1", "2"):
        p.line("rule ledger_impacts_run__ref:\n")
        p.line(f"    jobid: {jobid}\n")
    p.started = {k: (rule, t - 60.0) for k, (rule, t) in p.started.items()}
    for jobid in ("1", "2"):
        p.line(f"Finished jobid: {jobid} (Rule: ledger_impacts_run__ref)\n")
    assert p.durations["ledger_impacts_run__ref"] == [pytest.approx(60.0, abs=0.5)] * 2
    p.report(p.t0 + 120.0)
    assert "2 of 21 jobs, 2 of 10 runs done" in p.out.getvalue()
    assert p.out.getvalue().rstrip().endswith("about 4 min left")  # (8 x 60 + 10 + 0.5) / 2 = 245 s
    t = p.timing(p.t0 + 120.0)
    assert t["jobs"] == 2 and abs(t["snakemake_share"] - (1 - 120.0 / 240.0)) < 0.01


def test_on_a_cluster_the_time_left_counts_the_jobs_that_waited_at_once():
    """Through SLURM the jobs are submitted many at a time and a job's duration holds its wait in the
    queue. Four engine jobs of 10 s submitted together on two cores finish at 10, 10, 20 and 20 s:
    durations 10, 10, 20, 20 (mean 15 s), 60 s in 20 s, three at a time (Little's law). Left: 6 x 15 s
    over 3 = 30 s (what the 6 engine jobs take on the two slots), and the rules not seen yet at the
    table's cost over the cores, (10 x 1 + 0.5) / 2 = 5 s: 35 s. Over the two cores alone it would
    say 50 s, and the more jobs wait at once, the further off."""
    p = _progress({"ledger_impacts_run": 30.0, "ledger_impacts": 1.0})
    p.t_first = p.t0
    p.durations["ledger_impacts_run__ref"] = [10.0, 10.0, 20.0, 20.0]
    p.done["ledger_impacts_run__ref"] = 4
    assert p.at_once(p.t0 + 20.0) == pytest.approx(3.0)
    p.report(p.t0 + 20.0)
    assert p.out.getvalue().rstrip().endswith("about 35 s left")
    # run locally, the jobs cannot overlap more than the cores: the time left is over the cores
    p.durations["ledger_impacts_run__ref"] = [10.0, 10.0, 10.0, 10.0]
    assert p.at_once(p.t0 + 20.0) == 2.0


def test_the_jobs_of_a_group_job_are_timed_too():
    """Through SLURM a ledger bed and the impacts on it are one group job, whose block indents its
    jobs' rule lines: each job is timed from the block to its finished line."""
    p = _progress({})
    for s in [
        "[Tue Dec 22 03:55:17 2026] Group job ledger_bed (jobs in lexicogr. order):",
        "    [Tue Dec 22 03:55:17 2026]",
        "    rule ledger_bed_run:",
        "        jobid: 213",
        "    rule ledger_impacts_run__ref:",
        "        jobid: 212",
    ]:
        p.line(s + "\n")
    assert {k: r for k, (r, _) in p.started.items()} == {"213": "ledger_bed_run", "212": "ledger_impacts_run__ref"}
    p.line("Finished jobid: 212 (Rule: ledger_impacts_run__ref)\n")
    assert len(p.durations["ledger_impacts_run__ref"]) == 1


def test_what_follows_the_double_dash_goes_to_snakemake():
    a = run.parse(["studies", "--cores", "2", "--", "--dry-run", "--profile", "profiles/slurm"])
    assert (a.target, a.cores, a.snakemake_args) == ("studies", 2, ["--dry-run", "--profile", "profiles/slurm"])
    assert run.parse(["all"]).snakemake_args == []
    with pytest.raises(SystemExit):
        run.parse(["all", "--dry-run"])  # Snakemake's options only after --


def test_no_share_when_the_jobs_add_up_to_more_than_the_cores_had():
    """On a cluster a job's duration, start line to finished line, holds its time in the queue."""
    p = _progress({})
    p.durations["ledger_impacts_run__ref"] = [1e6]
    assert p.timing(p.t0 + 10.0)["snakemake_share"] is None
    p.durations["ledger_impacts_run__ref"] = [5.0]
    assert p.timing(p.t0 + 10.0)["snakemake_share"] == pytest.approx(0.75)


def test_a_target_is_estimated_from_its_own_measured_costs(tmp_path):
    """A rule measured on two targets (a fouling ensemble: 56 s in the studies, 120 s in the mechanism
    study) keeps both; each target's estimate takes its own, another target the latest of any."""
    table = tmp_path / "costs.json"
    run.write_costs(table, "studies", {"fouling_impacts_run": 56.0, "fouling_bed_run": 55.0}, "test")
    run.write_costs(table, "mechanisms", {"fouling_impacts_run": 120.0}, "test")
    assert run.load_costs("studies", [table]) == {"fouling_impacts_run": 56.0, "fouling_bed_run": 55.0}
    assert run.load_costs("mechanisms", [table])["fouling_impacts_run"] == 120.0
    assert run.load_costs("all", [table])["fouling_impacts_run"] == 120.0  # the latest of any target
