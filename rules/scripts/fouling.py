"""Snakemake script of rule fouling_figures: the fouling study's tables and figures."""
import json
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(snakemake.scriptdir).parents[1]))  # noqa: F821 (Snakemake's object)

from postprocess import fouling as pf  # noqa: E402

sm = snakemake  # noqa: F821
frames = {name: pd.read_csv(path) for name, path in sm.input.items()}
main = frames["main"]
reg = pf.regimes(main)
reg.to_csv(sm.output.regimes_csv, index=False)
ranges = pf.observed_ranges(reg)
ranges.to_csv(sm.output.ranges_csv, index=False)
pf.removal_onset(main).to_csv(sm.output.energy_csv, index=False)
rows = []
for name, df in frames.items():
    r = pf.regimes(df)
    r.insert(0, "variant", name)
    bed = json.loads(next(Path(sm.input[name]).parent.glob("beds/*/summary.json")).read_text())
    r.insert(1, "bed", bed["bed"])
    r.insert(2, "bed_connected_fraction", bed.get("connected_fraction"))
    r.insert(3, "bed_solid_fraction", bed.get("solid_fraction"))
    r.insert(4, "bed_coordination_number", bed.get("coordination_number"))
    rows.append(r)
pd.concat(rows).to_csv(sm.output.variants_csv, index=False)
pf.plot_regimes(reg, sm.output.regimes)
pf.plot_overview(ranges, sm.output.overview)
cal = pf.calibrate(frames, sm.params.gammas, **sm.params.calibration)
rows = [{"variant": p["variant"], "gamma_J_m2": p["gamma_J_m2"], "probability": p["probability"], "n": p["n"]}
        for p in cal["points"]]
rows.append({"variant": "calibrated (interpolated)", "gamma_J_m2": cal["gamma_J_m2"],
             "probability": cal["target_probability"], "n": None})
rows.append({"variant": "configured (materials.bronze.gamma)", "gamma_J_m2": sm.params.gamma,
             "probability": None, "n": None})
table = pd.DataFrame(rows)
table.insert(0, "target", f"p({cal['phenomenon']}) of {cal['batch']} at {cal['speed_mps']} m/s")
table.to_csv(sm.output.calibration_csv, index=False)

# the sintered bed (thesis 3.1.4): Fig 3.11's classes for each variant of fouling.sintered_figure
sintered = {name: pf.sintered_regimes(frames[name]) for name in sm.params.sintered}
rows = []
for name, reg in sintered.items():
    r = pf.sintered_ranges(reg)
    r.insert(0, "variant", name)
    rows.append(r)
pd.concat(rows).to_csv(sm.output.sintered_csv, index=False)
pf.plot_sintered(sintered, dict(sm.params.sintered), sm.output.sintered)
