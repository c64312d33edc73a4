#!/usr/bin/env python3
"""The incident's dump as configured (impacts.free_every, impacts.keep_every) against every frame of
every step: the same summaries?

    .venv/bin/python bench/dump_rate.py [--every 50] [--keep 50] [--limit 0] [RESULTS_DIR]

An impact run dumps the incident every step until its first contact is seen and while it touches
anything, and every ``free_every`` steps in flight after its first contact (liggghts_inputs/in.bed_impact);
of that dump it stores, in every stretch of frames touching or not, the first, the last and every
``keep_every``-th (liggghts_inputs.runs.impact.thin_incident_dump). Every change of contact state stays
exact, so no summary should move. This script reruns every thesis-law impact summary under
RESULTS_DIR/impacts (a `make figures` tree) twice on its own settled bed, once storing every step
and once with ``--every`` and ``--keep``, and compares what the summaries say: the velocity ratio
(every definition), the number of contacts, the last separation, and the stored dump's size. Prints
one JSON object; exit status 1 if a ratio moves by more than 1e-9 (absolute) or a last separation by
more than one step.
"""

import argparse
import dataclasses
import json
import sys
import tempfile
from pathlib import Path

from liggghts_inputs.config import Settings, load
from liggghts_inputs.runs.impact import simulate_impact
from postprocess.impact import summarise_impact

ROOT = Path(__file__).resolve().parent.parent

TOLERANCE = 1.0e-9


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="?", default=str(ROOT / "results"))
    ap.add_argument("--every", type=int, default=50, help="the dump interval in flight to compare [steps]")
    ap.add_argument("--keep", type=int, default=50, help="keep_every: the stored frames' interval [frames]")
    ap.add_argument("--limit", type=int, default=0, help="at most this many impacts (0: all)")
    a = ap.parse_args(argv)
    settings = Settings(load())
    paths = sorted(Path(a.results, "impacts", "gaebler").glob("*/*/case*/v*/summary.json"))
    if a.limit:
        paths = paths[:: max(1, len(paths) // a.limit)][: a.limit]
    rows, worst_ratio, worst_steps = [], 0.0, 0
    for p in paths:
        incident, case, v = p.parts[-4], p.parts[-3][4:], p.parts[-2][1:]
        label = p.parts[-5]
        base = settings.impact("gaebler", label, incident, case, v)
        bed_run = Path(a.results, "beds", "gaebler", label, "run")
        out = {}
        with tempfile.TemporaryDirectory() as tmp:
            for name, every, keep in (("every_step", 1, 1), ("configured", a.every, a.keep)):
                imp = dataclasses.replace(base, free_every=every, keep_every=keep)
                run = simulate_impact(imp, bed_run, Path(tmp, name, "run"))
                s = summarise_impact(imp, run, bed_summary=bed_run.parent / "summary.json")
                size = sum(f.stat().st_size for f in run.glob("dump.incident*"))
                out[name] = (s, size)
        (s1, b1), (sn, bn) = out["every_step"], out["configured"]
        d_ratio = max(abs((s1["ratios"][k] or 0.0) - (sn["ratios"][k] or 0.0)) for k in s1["ratios"])
        d_steps = (
            round(abs(s1["last_separation_s"] - sn["last_separation_s"]) / s1["dt_s"])
            if s1["last_separation_s"] is not None and sn["last_separation_s"] is not None
            else 0
        )
        worst_ratio, worst_steps = max(worst_ratio, d_ratio), max(worst_steps, d_steps)
        rows.append(
            {
                "impact": str(p.parent.relative_to(a.results)),
                "velocity_ratio": s1["velocity_ratio"],
                "ratio_change": d_ratio,
                "contacts": [s1["n_contacts"], sn["n_contacts"]],
                "last_separation_change_steps": d_steps,
                "dump_bytes": [b1, bn],
            }
        )
        print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    total = [sum(r["dump_bytes"][i] for r in rows) for i in (0, 1)]
    result = {
        "free_every": a.every,
        "keep_every": a.keep,
        "impacts": len(rows),
        "largest_ratio_change": worst_ratio,
        "largest_last_separation_change_steps": worst_steps,
        "contact_counts_changed": sum(r["contacts"][0] != r["contacts"][1] for r in rows),
        "dump_bytes_every_step": total[0],
        "dump_bytes_configured": total[1],
        "dump_size_ratio": round(total[1] / total[0], 4) if total[0] else None,
    }
    print(json.dumps(result, indent=1))
    return 0 if worst_ratio <= TOLERANCE and worst_steps <= 1 else 1


if __name__ == "__main__":
    sys.exit(main())
