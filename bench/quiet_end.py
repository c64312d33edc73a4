#!/usr/bin/env python3
"""A fouling impact whose outcome is decided ends early (config fouling.impact.quiet_fraction,
quiet_time): does any impact's class or removal count change, and how much engine time is saved?

    .venv/bin/python bench/quiet_end.py snapshot [RESULTS_DIR] OUT.json   # after a map ran one way
    .venv/bin/python bench/quiet_end.py compare OFF.json ON.json          # the two snapshots

A snapshot holds, for every impact of the main map (RESULTS_DIR/fouling/main/outcomes.csv), its
class (outcome), what the incident did, the particles removed, the simulated time, and the engine's
loop time (LIGGGHTS's "Loop time" lines of its log, summed) and wall time (run.json launch.wall_s).
The comparison prints one JSON object: the impacts compared, how many changed their class, what the
incident did or their removal count (each listed), and the engine time of both; exit status 1 if
any changed. Run the map with the rule off, snapshot, turn it on, rerun, snapshot, compare.
"""

import json
import re
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from liggghts_inputs.engine import read_log  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on")
KEYS = ("outcome", "incident", "removed")


def loop_seconds(run: Path) -> float:
    return sum(float(m.group(1)) for line in read_log(run).splitlines() if (m := LOOP.match(line)))


def snapshot(results: Path, out: Path) -> int:
    df = pd.read_csv(results / "fouling" / "main" / "outcomes.csv")
    rows = []
    for r in df.itertuples():
        run = next((results / "fouling" / "main" / "impacts").glob(f"*/{r.batch}/v{r.v_mps:g}/k{r.member}/run"))
        record = json.loads((run / "run.json").read_text())
        rows.append(
            {
                "batch": r.batch,
                "v_mps": float(r.v_mps),
                "member": int(r.member),
                "outcome": r.outcome,
                "incident": r.incident,
                "removed": int(r.removed),
                "t_end_s": float(r.t_end_s),
                "loop_s": loop_seconds(run),
                "wall_s": record["launch"]["wall_s"],
                "quiet": record["parameters"].get("quiet_time_s", 0.0) > 0,
            }
        )
    out.write_text(json.dumps({"results": str(results), "impacts": rows}, indent=1) + "\n")
    print(f"{out}: {len(rows)} impacts, engine loops {sum(r['loop_s'] for r in rows):.0f} s")
    return 0


def compare(a_path: Path, b_path: Path) -> int:
    a, b = (json.loads(Path(p).read_text())["impacts"] for p in (a_path, b_path))
    key = lambda r: (r["batch"], r["v_mps"], r["member"])  # noqa: E731
    bi = {key(r): r for r in b}
    changed = [
        {"impact": key(r), "off": {k: r[k] for k in KEYS}, "on": {k: bi[key(r)][k] for k in KEYS}}
        for r in a
        if key(r) in bi and any(r[k] != bi[key(r)][k] for k in KEYS)
    ]
    both = [r for r in a if key(r) in bi]
    loop = [sum(r["loop_s"] for r in both), sum(bi[key(r)]["loop_s"] for r in both)]
    wall = [sum(r["wall_s"] for r in both), sum(bi[key(r)]["wall_s"] for r in both)]
    sim = [sum(r["t_end_s"] for r in both), sum(bi[key(r)]["t_end_s"] for r in both)]
    result = {
        "impacts_compared": len(both),
        "missing": len(a) - len(both),
        "changed": len(changed),
        "changes": changed,
        "engine_loop_s": [round(x, 1) for x in loop],
        "engine_wall_s": [round(x, 1) for x in wall],
        "simulated_s": sim,
        "loop_time_saved_fraction": round(1 - loop[1] / loop[0], 4) if loop[0] else None,
        "ended_early": sum(bi[key(r)]["t_end_s"] < r["t_end_s"] - 1e-12 for r in both),
    }
    print(json.dumps(result, indent=1))
    return 1 if changed or len(both) == 0 else 0


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["snapshot"] and len(argv) in (2, 3):
        results = Path(argv[1]) if len(argv) == 3 else ROOT / "results"
        return snapshot(results, Path(argv[-1]))
    if argv[:1] == ["compare"] and len(argv) == 3:
        return compare(Path(argv[1]), Path(argv[2]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
