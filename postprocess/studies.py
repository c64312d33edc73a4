"""Small studies outside the thesis's own runs.

    .venv/bin/python -m postprocess.studies friction [--layers 9] [--speeds 1 8]

`friction`: the velocity ratio of a case-1 impact with the configured materials, with friction
off (mu = 0), with adhesion off (gamma = 0), and with both off, spin off and on. Writes
results/studies/friction_adhesion_<layers>_layers.csv. It shows which parts of the contact law
the bed's velocity ratio is sensitive to (README, "Agreement with the thesis").
"""
from __future__ import annotations

import argparse
import dataclasses
import tempfile
from pathlib import Path

import pandas as pd

from .bed import Bed
from .config import ROOT, Settings, load
from .impact import Impact, Settling, impact, settle

VARIANTS = {"as configured": {}, "mu = 0": {"mu": 0.0}, "gamma = 0": {"gamma": 0.0},
            "mu = 0, gamma = 0": {"mu": 0.0, "gamma": 0.0}}


def friction_adhesion(settings: Settings, layers: int, speeds, case: int = 1) -> pd.DataFrame:
    b = settings.cfg["beds"]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, change in VARIANTS.items():
            mats = {k: dataclasses.replace(settings.materials[b[k]], **change) for k in ("material", "wall", "incident")}
            for spin in (False, True):
                bed = Bed(mats["material"], mats["wall"], layers=layers, width=b["width"])
                st = Settling("gaebler", bed, mats["incident"], spin=spin)
                run = Path(tmp) / f"{len(rows)}"
                settle(st, run / "bed")
                for v in speeds:
                    s = impact(Impact(st, case, v), run / "bed" / "bed.restart", run / f"v{v}")
                    rows.append({"variant": name, "spin": spin, "layers": layers, "case": case, "v_mps": v,
                                 "velocity_ratio": s["velocity_ratio"]})
    return pd.DataFrame(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", choices=["friction"])
    ap.add_argument("--layers", type=int, default=9)
    ap.add_argument("--speeds", type=float, nargs="+", default=[1.0, 8.0])
    args = ap.parse_args(argv)
    df = friction_adhesion(Settings(load()), args.layers, args.speeds)
    out = ROOT / "results" / "studies" / f"friction_adhesion_{args.layers}_layers.csv"
    out.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(out, index=False, float_format="%.4f")
    print(df.pivot_table(index=["variant", "spin"], columns="v_mps", values="velocity_ratio").round(3))


if __name__ == "__main__":
    main()
