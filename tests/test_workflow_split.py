"""Simulate once, analyse many times: every run is a simulation job (engine, decks -> run directory)
and an analysis job (run directory -> summary). Changing an analysis module or a study's plans no
engine run; changing a deck does. Run on a copy of the workflow (editing its files leaves this checkout alone).

A bare `touch` replans nothing at all with Snakemake 9, which reruns a job for a newer input only if
the input's checksum changed too; the tests therefore change the content (a comment line)."""

import gzip
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import copy_workflow

TARGET = "results/impacts/gaebler/nylon-7x1x3/steel/case1/v3/summary.json"


def _snakemake(work: Path, *args) -> str:
    cmd = [sys.executable, "-m", "snakemake", TARGET, "-c2", *args]
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def _edit(path: Path) -> None:
    """A change that alters the file but not what it does: a comment line at the end."""
    with open(path, "a") as fh:
        fh.write("\n# edited by tests/test_workflow_split.py\n")


def _planned(work: Path) -> set[str]:
    """The rules `snakemake -n` would run (its job-count table)."""
    out = _snakemake(work, "-n", "--quiet", "rules")
    return set(re.findall(r"^(\w+)\s+\d+\s*$", out, flags=re.M)) - {"total"}


@pytest.fixture(scope="module")
def workflow(engine, tmp_path_factory):
    work = tmp_path_factory.mktemp("split")
    copy_workflow(work)
    _snakemake(work)
    return work


def test_a_run_is_a_simulation_job_and_an_analysis_job(workflow):
    """The impact's run directory holds the engine's outputs, its dumps gzipped, and run.json with
    the provenance; the summary beside it carries the same provenance."""
    run = workflow / Path(TARGET).parent / "run"
    record = json.loads((run / "run.json").read_text())
    summary = json.loads((workflow / TARGET).read_text())
    assert record["kind"] == "impact" and record["engine_failure"] is None
    assert summary["provenance"] == record["provenance"]
    assert {"engine_source_sha256", "law_source_sha256", "deck_sha256"} <= set(record["provenance"])
    assert not list(run.glob("dump.*[!z]")), "every dump is stored gzipped"
    with gzip.open(run / "dump.incident.gz", "rt") as fh:
        assert fh.readline().startswith("ITEM: TIMESTEP")
    assert summary["velocity_ratio"] > 0


def test_touching_an_analysis_module_plans_no_simulation(workflow):
    """Edit the modules that measure runs: the dry run lists the analysis jobs only, and running
    them gives the same summary from the same dumps."""
    assert _planned(workflow) == set()
    before = (workflow / TARGET).read_text()
    for module in ("collision.py", "dump.py", "impact.py"):
        _edit(workflow / "postprocess" / module)
    planned = _planned(workflow)
    # and the stamp of the analysis sources (results/.sources/summary.json), a hash of files
    assert planned == {"settle_bed", "impact", "sources_stamp"}, planned
    assert not any(rule.endswith("_run") for rule in planned)
    _snakemake(workflow)
    assert (workflow / TARGET).read_text() == before


def test_touching_a_study_plans_no_simulation(workflow):
    """A study's module (liggghts_inputs/studies/) decides which runs exist, not what a run does (its
    definition is a parameter of its job): editing every one of them plans nothing."""
    assert _planned(workflow) == set()
    for module in sorted((workflow / "liggghts_inputs" / "studies").glob("*.py")):
        _edit(module)
    assert _planned(workflow) == set()


def test_touching_a_deck_plans_its_simulations(workflow):
    """A deck is a simulation input: the runs that read it are planned again, and their analyses."""
    _edit(workflow / "liggghts_inputs" / "in.bed_impact")
    planned = _planned(workflow)
    assert {"impact_run", "impact"} <= planned, planned
