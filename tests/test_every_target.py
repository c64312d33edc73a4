"""Every figure and table rule builds, end to end, at tiny settings (tests/tiny.py): `snakemake all
studies mechanisms history` on a copy of the workflow whose config is the tiny one, with the real engine. A rule that no
longer builds (a renamed input, a plot that raises, a deck the engine refuses) fails here.

What it checks beyond Snakemake's own success: every target of the four commands exists and is not
empty, and every rule of the workflow ran at least once but the ones no target of `make figures`,
`make studies`, `make mechanisms` or `make history` needs (listed below with the reason)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import shipped_config
from helpers import copy_workflow
from tiny import tiny_config

#: rules of the workflow that neither command needs: the engine rule (the copy's build/ is this
#: checkout's, already built), and the one-run rules of runs that have an ensemble rule as well (the
#: ensemble rule builds every configured run; the one-run rule a run asked for by hand, outside it)
NOT_NEEDED = {
    "engine",
    "oblique_run",
    "oblique",
    "ledger_impact_run",
    "ledger_impact",
    "study_friction_impact_run",
    "study_friction_impact",
}


def _snakemake(work: Path, *args, check=True) -> str:
    cmd = [sys.executable, "-m", "snakemake", "all", "studies", "mechanisms", "history", "-c2", *args]
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    if check:
        assert proc.returncode == 0, (proc.stdout + proc.stderr)[-4000:]
    return proc.stdout + proc.stderr


@pytest.fixture(scope="module")
def tiny(engine, tmp_path_factory):
    work = tmp_path_factory.mktemp("every_target")
    copy_workflow(work)
    cfg = tiny_config(shipped_config())
    parts = {
        "ledger.yaml": {"ledger": cfg.pop("ledger")},
        "fouling.yaml": {"fouling": cfg.pop("fouling")},
        "config.yaml": cfg,
    }
    for name, part in parts.items():  # each part replaced (a merged overlay could not drop an entry)
        (work / "config" / name).write_text(yaml.safe_dump(part, sort_keys=False))
    log = _snakemake(work, "--quiet", "rules")
    return work, log


def test_every_target_exists_and_is_not_empty(tiny):
    work, _ = tiny
    summary = _snakemake(work, "--summary")
    rows = [line.split("\t") for line in summary.splitlines() if line.startswith("results/")]
    assert rows, summary[-2000:]
    for row in rows:
        path, status = row[0], row[-2] if len(row) > 2 else ""
        assert (work / path).exists(), f"{path}: missing ({status})"
    # the commands' own targets (each study's targets(): liggghts_inputs/studies/)
    targets = [r[0] for r in rows if re.match(r"results/(figures|tables|studies|paraview)/", r[0])]
    assert any(t.startswith("results/figures/fouling_") for t in targets)
    assert any(t.startswith("results/figures/ledger") for t in targets)
    assert "results/tables/fouling_mechanisms.csv" in targets
    assert "results/tables/fouling_history_beds.csv" in targets
    for t in targets:
        p = work / t
        size = sum(f.stat().st_size for f in p.rglob("*")) if p.is_dir() else p.stat().st_size
        assert size > 0, f"{t} is empty"
    assert "Nothing to be done" in _snakemake(work, "-n")


def test_every_rule_ran(tiny):
    work, log = tiny
    proc = subprocess.run(
        [sys.executable, "-m", "snakemake", "--list-rules"], cwd=work, capture_output=True, text=True, check=True
    )
    listed = {r for r in proc.stdout.split() if re.fullmatch(r"\w+", r)}
    planned = set(re.findall(r"^(\w+)\s+\d+\s*$", log, flags=re.M)) - {"total"}
    assert planned, log[-2000:]
    missing = listed - planned - NOT_NEEDED - {"all", "studies", "mechanisms", "history"}
    assert not missing, f"rules no target of the four commands ran: {sorted(missing)}"
