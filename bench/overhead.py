#!/usr/bin/env python3
"""Snakemake's own share of a workflow's wall time: the wall time against what the engines did.

    .venv/bin/python bench/overhead.py RESULTS_DIR WALL_SECONDS [CORES]
    .venv/bin/python bench/overhead.py RESULTS_DIR logs/<target>.timing.json   # after tools/run.py

Sums, over every run directory under RESULTS_DIR, LIGGGHTS's ``Loop time of T on N procs`` lines
(the time steps themselves, T x N core-seconds) and the engine processes' wall time (``run.json``
``launch.wall_s``: start-up, reading the restart, the loops, writing the dumps). Of the cores'
WALL_SECONDS x CORES the rest is the workflow's: Snakemake (DAG, scheduling, job start), the
analysis jobs, gzip of the dumps. With tools/run.py's timing file instead of the wall time, only
the runs written while that run ran count, and beside the engines stand the jobs' summed
durations: what of the cores' time no job filled is Snakemake's own share (DAG, scheduling, job
start, idle cores). Prints one JSON line.
"""

import json
import re
import sys
from pathlib import Path

from liggghts_inputs.engine.launch import read_log

LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs")


def main(root: Path, wall: float, cores: int, since: float = 0.0, until: float = float("inf")) -> dict:
    loops = engine = 0.0
    runs = 0
    for record in root.rglob("run.json"):
        run = record.parent
        if run.name.startswith(".") or not since <= record.stat().st_mtime <= until:
            continue
        rec = json.loads(record.read_text())
        runs += 1
        ranks = int(rec.get("mpi_ranks") or 1)
        engine += float((rec.get("launch") or {}).get("wall_s") or 0.0) * ranks
        try:
            text = read_log(run)
        except FileNotFoundError:
            continue
        for line in text.splitlines():
            m = LOOP.match(line)
            if m:
                loops += float(m.group(1)) * int(m.group(2))
    budget = wall * cores
    return {
        "runs": runs,
        "wall_s": wall,
        "cores": cores,
        "engine_loop_core_s": round(loops, 1),
        "engine_process_core_s": round(engine, 1),
        "loop_share": round(loops / budget, 3),
        "engine_share": round(engine / budget, 3),
        "workflow_share": round(1.0 - engine / budget, 3),
    }


if __name__ == "__main__":
    root = Path(sys.argv[1])
    if sys.argv[2].endswith(".json"):
        t = json.loads(Path(sys.argv[2]).read_text())
        out = main(root, t["wall_s"], t["cores"], since=t["started_epoch_s"], until=t["started_epoch_s"] + t["wall_s"])
        out.update(jobs=t["jobs"], job_core_s=t["job_core_s"], snakemake_share=t["snakemake_share"])
        print(json.dumps(out))
    else:
        print(json.dumps(main(root, float(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 2)))
