"""Launch stress benchmark: many short engine runs, two at a time, through the project's launcher.

    .venv/bin/python bench/launch_stress.py [--runs 300] [--parallel 2]

Each run is a real LIGGGHTS run of liggghts_inputs/in.two_spheres (a 1 m/s thesis-law collision,
200 steps) started by liggghts_inputs.engine.launch.run_deck, as every workflow run is: an isolated MPI
singleton, launch failures retried. Counts runs that failed, and launches that had to be retried.
Target: zero failures. Writes results/bench/launch_stress.json.
"""

import argparse
import json
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from liggghts_inputs.engine.launch import EngineFailure, run_deck

ROOT = Path(__file__).resolve().parent.parent


def one(work: Path, i: int):
    try:
        out = run_deck(
            "in.two_spheres",
            {"law": "gaebler", "v": "1.0", "tend": "1.4e-5", "dump_every": "100"},
            {},
            work / f"run{i:04d}",
        )
    except EngineFailure as exc:
        return {"ok": False, "error": str(exc)[:500]}
    launch = json.loads((out / "run.json").read_text())["launch"]
    return {"ok": True, "retries": launch["attempts"] - 1}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=300)
    ap.add_argument("--parallel", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.time()
        with ThreadPoolExecutor(args.parallel) as pool:
            results = list(pool.map(lambda i: one(Path(tmp), i), range(args.runs)))
        wall = time.time() - t0
    failed = [r for r in results if not r["ok"]]
    record = {
        "runs": args.runs,
        "parallel": args.parallel,
        "failed_runs": len(failed),
        "retried_launches": sum(r.get("retries", 0) for r in results),
        "wall_s": round(wall, 1),
        "s_per_run": round(wall * args.parallel / args.runs, 3),
        "first_failures": [r["error"] for r in failed[:3]],
    }
    (ROOT / "results" / "bench").mkdir(parents=True, exist_ok=True)
    (ROOT / "results" / "bench" / "launch_stress.json").write_text(json.dumps(record, indent=2) + "\n")
    print(json.dumps(record, indent=2))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
