#!/usr/bin/env python3
"""The incident's dump in flight (config impacts.free_every) against every step: same summaries?

    .venv/bin/python bench/dump_rate.py [--every 50] [--limit 0] [RESULTS_DIR]

An impact run dumps the incident every step until its first contact is seen and while it touches
anything, and every ``free_every`` steps in flight after its first contact (liggghts_inputs/in.bed_impact).
The velocity ratio is the rebound after the last separation, whose step is dumped exactly, so it should
not move. This script reruns every thesis-law impact summary under RESULTS_DIR/impacts (a `make
figures` tree) twice on its own settled bed, once dumping every step and once every ``--every`` steps
in flight, and compares what the summaries say: the velocity ratio (every definition), the number of
contacts, the last separation, and the dump's size. Prints one JSON object; exit status 1 if a ratio
moves by more than 1e-9 (absolute) or a last separation by more than one step.
"""
import argparse
import dataclasses
import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from liggghts_inputs.config import Settings, load  # noqa: E402
from liggghts_inputs.impact import simulate_impact  # noqa: E402
from postprocess.impact import summarise_impact  # noqa: E402

TOLERANCE = 1.0e-9


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="?", default=str(ROOT / "results"))
    ap.add_argument("--every", type=int, default=50, help="the dump interval in flight to compare [steps]")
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
            for every in (1, a.every):
                imp = dataclasses.replace(base, free_every=every)
                run = simulate_impact(imp, bed_run, Path(tmp, f"e{every}", "run"))
                s = summarise_impact(imp, run, bed_summary=bed_run.parent / "summary.json")
                size = sum(f.stat().st_size for f in run.glob("dump.incident*"))
                out[every] = (s, size)
        (s1, b1), (sn, bn) = out[1], out[a.every]
        d_ratio = max(abs((s1["ratios"][k] or 0.0) - (sn["ratios"][k] or 0.0)) for k in s1["ratios"])
        d_steps = (round(abs(s1["last_separation_s"] - sn["last_separation_s"]) / s1["dt_s"])
                   if s1["last_separation_s"] is not None and sn["last_separation_s"] is not None else 0)
        worst_ratio, worst_steps = max(worst_ratio, d_ratio), max(worst_steps, d_steps)
        rows.append({"impact": str(p.parent.relative_to(a.results)), "velocity_ratio": s1["velocity_ratio"],
                     "ratio_change": d_ratio, "contacts": [s1["n_contacts"], sn["n_contacts"]],
                     "last_separation_change_steps": d_steps, "dump_bytes": [b1, bn]})
        print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    total = [sum(r["dump_bytes"][i] for r in rows) for i in (0, 1)]
    result = {"free_every": a.every, "impacts": len(rows), "largest_ratio_change": worst_ratio,
              "largest_last_separation_change_steps": worst_steps,
              "contact_counts_changed": sum(r["contacts"][0] != r["contacts"][1] for r in rows),
              "dump_bytes_every_step": total[0], "dump_bytes_free_every": total[1],
              "dump_size_ratio": round(total[1] / total[0], 4) if total[0] else None}
    print(json.dumps(result, indent=1))
    return 0 if worst_ratio <= TOLERANCE and worst_steps <= 1 else 1


if __name__ == "__main__":
    sys.exit(main())
