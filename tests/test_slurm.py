"""A real one-node SLURM cluster (profiles/slurm/local_cluster.sh: Debian's slurm-wlm and munge,
slurmctld and slurmd on this machine), a small sweep through the SLURM profile (profiles/slurm), and
the same summaries as a local run. Skipped, with the reason, only where the daemons cannot start."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from liggghts_inputs.engine.launch import read_log

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "profiles" / "slurm" / "local_cluster.sh"
IMPACT = "results/impacts/gaebler/nylon-7x1x3/steel/case1/v3/summary.json"
COLLISION = "results/collisions/gaebler/sphere-sphere/steel-nylon/v1/summary.json"
BED_RUN = "results/beds/gaebler/nylon-7x1x3/run"


@pytest.fixture(scope="module")
def cluster(engine, tmp_path_factory):
    base = tmp_path_factory.mktemp("slurm")
    env = {**os.environ, "BED_IMPACT_SLURM_DIR": str(base / "cluster"), "BED_IMPACT_SLURM_PORT": "16837"}
    start = subprocess.run(["bash", str(SCRIPT), "start"], capture_output=True, text=True, env=env, timeout=600)
    if start.returncode != 0:
        subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, env=env)
        pytest.skip(f"the local SLURM cluster did not start: {start.stderr.strip()[-500:]}")
    env["SLURM_CONF"] = str(base / "cluster" / "slurm.conf")
    yield env
    subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, env=env, timeout=120)


def _snakemake(work: Path, env: dict, *extra) -> subprocess.CompletedProcess:
    work.mkdir(parents=True, exist_ok=True)
    (work / "mpi.yaml").write_text("mpi:\n  beds: {nylon-7x1x3: 2}\n")
    cmd = [
        sys.executable,
        "-m",
        "snakemake",
        IMPACT,
        COLLISION,
        "--snakefile",
        str(ROOT / "Snakefile"),
        "--configfile",
        str(ROOT / "config" / "config.yaml"),
        str(work / "mpi.yaml"),
        *extra,
    ]
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True, env=env, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def test_a_sweep_through_the_slurm_profile_gives_the_local_summaries(cluster, tmp_path):
    """Every simulation job is an sbatch job of its own (the settling and the impact on 2 ranks:
    --ntasks 2, started by srun through PMIx), the analyses run in the submitting Snakemake, and the
    summaries equal a local run's (velocity ratio and restitution to 1e-12: the same engine on the
    same ranks)."""
    slurm = tmp_path / "slurm"
    _snakemake(
        slurm,
        cluster,
        "--profile",
        str(ROOT / "profiles" / "slurm"),
        "--slurm-no-account",
        "--slurm-keep-successful-logs",
        "--default-resources",
        "slurm_partition=local",
        "-j",
        "4",
    )
    local_env = {k: v for k, v in cluster.items() if k != "SLURM_CONF"}
    local = tmp_path / "local"
    _snakemake(local, local_env, "-c2")
    logs = slurm / ".snakemake" / "slurm_logs"
    ran = sorted(p.name for p in logs.iterdir())
    # (a configured collision runs in its ensemble's engine job, rule collisions_run__<ensemble>)
    assert {"rule_settle_bed_run", "rule_impact_run"} <= set(ran), ran
    assert any(name.startswith(("rule_collision_run", "rule_collisions_run__")) for name in ran), ran
    assert not any(name in ran for name in ("rule_collision", "rule_settle_bed", "rule_impact"))
    bed_log = read_log(slurm / BED_RUN)
    assert "2 by 1 by 1 MPI processor grid" in bed_log and "on 2 procs" in bed_log
    assert json.loads((slurm / BED_RUN / "run.json").read_text())["variables"].get("px") == "2"
    a, b = (json.loads((w / IMPACT).read_text()) for w in (slurm, local))
    assert (a["mpi_ranks"], b["mpi_ranks"]) == (2, 2)
    assert a["velocity_ratio"] == pytest.approx(b["velocity_ratio"], rel=1e-12)
    c, d = (json.loads((w / COLLISION).read_text()) for w in (slurm, local))
    assert c["restitution"] == pytest.approx(d["restitution"], rel=1e-12)
