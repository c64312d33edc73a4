"""A bed's runs on several MPI ranks through the workflow: config mpi -> Snakemake resources
(mpi=<launcher>, tasks=<ranks>, as many threads) -> the launcher -> LIGGGHTS's processor grid."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from liggghts_inputs.engine.launch import read_log

ROOT = Path(__file__).resolve().parent.parent
TARGET = "results/impacts/gaebler/nylon-7x1x3/steel/case1/v3/summary.json"
BED_RUN = "results/beds/gaebler/nylon-7x1x3/run"


def _run(tmp_path, name, ranks, *extra):
    cfg = tmp_path / f"{name}.yaml"
    cfg.write_text(yaml.safe_dump({"mpi": {"beds": {"nylon-7x1x3": ranks}}}))
    work = tmp_path / name
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        TARGET,
        "-c2",
        "--snakefile",
        str(ROOT / "Snakefile"),
        "--directory",
        str(work),
        "--configfile",
        str(ROOT / "config" / "config.yaml"),
        str(cfg),
        *extra,
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work, proc.stdout + proc.stderr


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="OpenMPI's mpirun not installed")
def test_bed_runs_on_the_ranks_the_config_gives(engine, tmp_path):
    """With mpi.beds = {nylon-7x1x3: 2} the settling and the impact are Snakemake jobs with
    resources tasks=2 and 2 threads, LIGGGHTS runs them on a 2 by 1 by 1 grid (the planar bed cut
    along x, through the impact point), and the velocity ratio equals the 1-rank workflow's to 1e-9
    (both sum the same forces; round-off could differ, and measured it does not)."""
    serial, _ = _run(tmp_path, "serial", 1)
    par, log = _run(tmp_path, "mpi", 2, "--printshellcmds")
    assert "tasks=2" in log
    for path in (BED_RUN, str(Path(TARGET).parent / "run")):
        text = read_log(par / path)
        assert "2 by 1 by 1 MPI processor grid" in text and "on 2 procs" in text, path
        assert "on 1 procs" in read_log(serial / path)
    a = json.loads((serial / TARGET).read_text())
    b = json.loads((par / TARGET).read_text())
    assert (a["mpi_ranks"], b["mpi_ranks"]) == (1, 2)
    assert b["velocity_ratio"] == pytest.approx(a["velocity_ratio"], abs=1e-9)
