#!/usr/bin/env python3
"""The deposition kernel of a fouling map at a diameter and speed, or over a flow (docs/fouling.md,
"The deposition kernel"; postprocess/kernel.py).

    .venv/bin/python tools/kernel.py main --d 40e-6 --v 0.7
    .venv/bin/python tools/kernel.py main --speeds lognormal:0.7:0.3 --sizes lognormal:40e-6:10e-6
    .venv/bin/python tools/kernel.py pressed3M --d 40e-6 --v 0.7 --make   # run the map first if missing

It reads the variant's impacts (results/fouling/<variant>/outcomes.csv; ``--make`` builds them with
tools/run.py, which says how long that takes) and prints P(stick) and the removed and net deposited
mass per impact with their 95 % intervals, or a flow's expectations. A distribution is
``lognormal:MEAN:SD``, ``normal:MEAN:SD`` or ``samples:X1,X2,...`` (speeds in m/s, diameters in m).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

from liggghts_inputs import config as configuration
from liggghts_inputs.studies.fouling import Study
from postprocess import kernel

ROOT = Path(__file__).resolve().parents[1]


def distribution(text: str) -> dict:
    kind, _, rest = text.partition(":")
    if kind == "samples":
        return {"samples": [float(x) for x in rest.split(",")]}
    try:
        mean, sd = (float(x) for x in rest.split(":"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: lognormal:MEAN:SD, normal:MEAN:SD or samples:X1,X2,...") from None
    return {kind: {"mean": mean, "sd": sd}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("variant", help="a fouling variant (main: the configured study)")
    ap.add_argument("--d", type=float, help="incident diameter [m]")
    ap.add_argument("--v", type=float, help="impact speed [m/s]")
    ap.add_argument("--speeds", type=distribution, help="a flow's speeds")
    ap.add_argument("--sizes", type=distribution, help="a flow's diameters")
    ap.add_argument("--make", action="store_true", help="build the variant's map first if it is missing")
    ap.add_argument("--bootstrap", type=int, help="bootstrap resamples of the intervals (default: fouling.kernel)")
    ap.add_argument("--root", type=Path, default=ROOT, help="the workflow's directory (its results/)")
    args = ap.parse_args(argv)
    point, flow = args.d is not None and args.v is not None, args.speeds is not None and args.sizes is not None
    if point == flow:
        ap.error("give either --d and --v, or --speeds and --sizes")
    study = Study(configuration.load()).variant_study(args.variant)  # an unknown variant: its error
    outcomes = args.root / "results" / "fouling" / args.variant / "outcomes.csv"
    if not outcomes.exists():
        target = outcomes.relative_to(args.root)
        if not args.make:
            print(
                f"no map of {args.variant} yet ({target}): add --make, or run `.venv/bin/python tools/run.py {target}`",
                file=sys.stderr,
            )
            return 1
        subprocess.run([sys.executable, str(ROOT / "tools" / "run.py"), str(target)], cwd=args.root, check=True)
    df = pd.read_csv(outcomes)
    table = kernel.kernel_table(df)
    reps = kernel.replicates(df, args.bootstrap or study.f["kernel"]["bootstrap"])
    rho = study.incident_material.rho
    if point:
        e = kernel.evaluate(table, reps, args.d, args.v, rho)
        out = {k: (bool(v[0]) if k == "inside" else float(v[0])) for k, v in e.items()}
        out.update({"variant": args.variant, "d_m": args.d, "v_mps": args.v})
    else:
        out = {
            "variant": args.variant,
            **kernel.flow(table, reps, args.speeds, args.sizes, rho, n=study.f["kernel"]["draws"]),
        }
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
