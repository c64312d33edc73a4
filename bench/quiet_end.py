#!/usr/bin/env python3
"""A fouling impact whose outcome is decided ends early (config fouling.impact.quiet_fraction,
quiet_time): does any impact's class or removal count change, and how much engine time is saved?

    .venv/bin/python bench/quiet_end.py snapshot [RESULTS_DIR] OUT.json   # after a map ran one way
    .venv/bin/python bench/quiet_end.py compare OFF.json ON.json          # the two snapshots
    .venv/bin/python bench/quiet_end.py movers [RESULTS_DIR]                # what keeps runs to t_max going

A snapshot holds, for every impact of the main map (RESULTS_DIR/fouling/main/outcomes.csv), its
class (outcome), what the incident did, the particles removed, the simulated time, and the engine's
loop time (LIGGGHTS's "Loop time" lines of its log, summed) and wall time (run.json launch.wall_s).
The comparison prints one JSON object: the impacts compared, how many changed their class, what the
incident did or their removal count (each listed), and the engine time of both; exit status 1 if
any changed. Run the map with the rule off, snapshot, turn it on, rerun, snapshot, compare.

``movers`` reads the final states of the main map's impacts that ran to t_max and says, for each,
which atoms are still faster than the quiet speed (run.json's ``v_quiet``): bed particles or the
incident, touching nothing (a cluster of one), in a cluster off the bed, or in the bed, rising or
falling (contacts and clusters as the classification finds them, postprocess/fouling.py), and how
many runs have only bed particles that touch nothing and rise.
"""

import json
import re
import sys
from pathlib import Path

import pandas as pd

from liggghts_inputs.engine.launch import read_log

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


def movers(results: Path) -> int:
    from collections import Counter

    import numpy as np

    from postprocess.dump import _read_text, dump_file
    from postprocess.fouling import _clusters, final_state

    kinds, only_free_rising, runs = Counter(), 0, 0
    for record_path in sorted((results / "fouling" / "main" / "impacts").glob("*/*/*/k*/run/run.json")):
        record = json.loads(record_path.read_text())
        variables = record["variables"]
        t_max = float(variables["t_max"])
        if float(variables.get("t_quiet", 0)) <= 0:
            continue
        run = record_path.parent
        f = final_state(run)
        if f["step"] * float(record["dt_s"]) < t_max * (1 - 1e-6):
            continue  # ended before t_max
        runs += 1
        box = _read_text(dump_file(run, "dump.final")).splitlines()[5:7]
        period = tuple(float(b.split()[1]) - float(b.split()[0]) for b in box)
        pos = np.column_stack([f["x"], f["y"], f["z"]])
        k, labels, _ = _clusters(pos, f["radius"], period)
        size = np.bincount(labels, minlength=k)
        grounded = np.zeros(k, dtype=bool)
        grounded[np.unique(labels[f["z"] < f["radius"]])] = True
        speed = np.sqrt(f["vx"] ** 2 + f["vy"] ** 2 + f["vz"] ** 2)
        fast = np.flatnonzero(speed > float(variables["v_quiet"]))
        seen = set()
        for i in fast:
            where = (
                "free"
                if size[labels[i]] == 1
                else ("in the bed" if grounded[labels[i]] else "in a cluster off the bed")
            )
            body = "incident" if f["type"][i] == 2 else "bed particle"
            seen.add(f"{body} {where}, {'rising' if f['vz'][i] > 0 else 'falling'}")
        for kind in seen:
            kinds[kind] += 1
        only_free_rising += seen == {"bed particle free, rising"}
    print(
        json.dumps(
            {
                "runs_to_t_max": runs,
                "only_free_rising_bed_particles": only_free_rising,
                "runs_with": dict(kinds.most_common()),
            },
            indent=1,
        )
    )
    return 0


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["snapshot"] and len(argv) in (2, 3):
        results = Path(argv[1]) if len(argv) == 3 else ROOT / "results"
        return snapshot(results, Path(argv[-1]))
    if argv[:1] == ["compare"] and len(argv) == 3:
        return compare(Path(argv[1]), Path(argv[2]))
    if argv[:1] == ["movers"] and len(argv) in (1, 2):
        return movers(Path(argv[1]) if len(argv) == 2 else ROOT / "results")
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
