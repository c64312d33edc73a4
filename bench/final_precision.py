#!/usr/bin/env python3
"""How many digits does the fouling classification need? Every impact of a map classified from its
final state as stored, and from the same state rounded to fewer significant digits.

    .venv/bin/python bench/final_precision.py [RESULTS_DIR] [--variant main] [--digits 6] [--round velocities]

The classification (postprocess/fouling.py) finds the contacts of the final state geometrically: two
bodies touch where they overlap. In a micron bed the overlaps are about 1e-10 m, below the 1e-9 m
that LIGGGHTS's default dump format (6 significant digits of a position of 1e-4 m) resolves; the
impact deck therefore writes dump.final to 10 digits. This prints one JSON object: the impacts
compared, the contacts found at both precisions, and how many changed their class, what the incident
did, their removal or their loosened count, with the changed ones listed (what a map drawn from
6-digit final states got wrong). ``--round velocities`` rounds the velocities alone (at 6 digits: on
the main map and the sintered, gamma0005 and mu01 maps, 780 impacts, none changed; at 4: on the main
map and the mechanism study's sintered_mech, 580 impacts stored at 6, none changed); with ``--decimals``
the digits are decimals of m/s (the deck writes 5, 10 um/s: on the same 580 impacts, none changed).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from liggghts_inputs import config as cfg
from liggghts_inputs.studies import fouling
from postprocess import fouling as pf

ROOT = Path(__file__).resolve().parent.parent

KEYS = ("outcome", "incident", "removed", "loosened")


COLUMNS = {"all": ("mass", "radius", "x", "y", "z", "vx", "vy", "vz"), "velocities": ("vx", "vy", "vz")}


def rounded(state: dict, digits: int, columns=COLUMNS["all"], decimals: bool = False) -> dict:
    """``state`` with its float ``columns`` rounded to ``digits`` significant digits (as %.<digits>g
    writes it), or with ``decimals`` to ``digits`` decimals of the SI unit (as %.<digits>f writes it)."""
    out = dict(state)
    fmt = f".{digits}f" if decimals else f".{digits}g"
    for c in columns:
        out[c] = np.array([float(format(v, fmt)) for v in np.asarray(state[c], dtype=float)])
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", type=Path, default=ROOT / "results")
    ap.add_argument("--variant", default="main", help="the fouling map (main, or a name of fouling.variants)")
    ap.add_argument("--digits", type=int, default=6, help="significant digits of the rounded state (6: LIGGGHTS's %%g)")
    ap.add_argument("--round", choices=sorted(COLUMNS), default="all", help="the columns to round")
    ap.add_argument("--decimals", action="store_true", help="--digits counts decimals (%%.Nf), not significant digits")
    args = ap.parse_args(argv)
    study = fouling.Study(cfg.load(), where="config").variant_study(args.variant)
    rise = study.f["classify"]["rise"]
    df = pd.read_csv(args.results / "fouling" / args.variant / "outcomes.csv")
    changed, contacts = [], [0, 0]
    for r in df.itertuples():
        imp = study.impact(r.batch, r.v_mps, r.member)
        run = next(
            (args.results / "fouling" / args.variant / "impacts").glob(f"*/{r.batch}/v{r.v_mps:g}/k{r.member}/run")
        )
        state = pf.final_state(run)
        s = imp.settling
        both = [
            pf.classify(x, s.bed.period(), s.gravity, rise * s.bed.d, reach=study.classify_reach)
            for x in (state, rounded(state, args.digits, COLUMNS[args.round], args.decimals))
        ]
        contacts[0] += both[0]["contacts"]
        contacts[1] += both[1]["contacts"]
        if any(both[0][k] != both[1][k] for k in KEYS):
            changed.append(
                {
                    "impact": [r.batch, float(r.v_mps), int(r.member)],
                    "stored": {k: both[0][k] for k in KEYS},
                    f"{args.digits}_digits": {k: both[1][k] for k in KEYS},
                }
            )
    result = {
        "variant": args.variant,
        "impacts": len(df),
        "digits": args.digits,
        "rounded": args.round,
        "decimals": args.decimals,
        "contacts_stored": contacts[0],
        f"contacts_{args.digits}_digits": contacts[1],
        "changed": len(changed),
        "changed_outcome": sum(c["stored"]["outcome"] != c[f"{args.digits}_digits"]["outcome"] for c in changed),
        "changed_removed": sum(c["stored"]["removed"] != c[f"{args.digits}_digits"]["removed"] for c in changed),
        "changes": changed,
    }
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
