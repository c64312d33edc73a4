"""Snakemake script of the fouling study's table and figure rules (rules/fouling.smk): one
function per rule, each reading only the ensembles its rule names."""

import json
from pathlib import Path

import pandas as pd

from postprocess import fouling as pf
from postprocess import fouling_figures as ff

sm = snakemake  # noqa: F821
frames = {name: pd.read_csv(path) for name, path in sm.input.items()}


def regimes():
    reg = pf.regimes(frames["main"])
    reg.to_csv(sm.output.csv, index=False)
    ff.plot_regimes(reg, sm.output.png)


def ranges():
    ranges = pf.observed_ranges(pf.regimes(frames["main"]))
    ranges.to_csv(sm.output.csv, index=False)
    ff.plot_overview(ranges, sm.output.png)


def removal_energy():
    pf.removal_onset(frames["main"]).to_csv(sm.output.csv, index=False)


def variants():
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
    pd.concat(rows).to_csv(sm.output.csv, index=False)


def calibration():
    cal = pf.calibrate(frames, sm.params.gammas, **sm.params.calibration)
    rows = [
        {"variant": p["variant"], "gamma_J_m2": p["gamma_J_m2"], "probability": p["probability"], "n": p["n"]}
        for p in cal["points"]
    ]
    rows.append(
        {
            "variant": "calibrated (interpolated)",
            "gamma_J_m2": cal["gamma_J_m2"],
            "probability": cal["target_probability"],
            "n": None,
        }
    )
    rows.append(
        {
            "variant": "configured (materials.bronze.gamma)",
            "gamma_J_m2": sm.params.gamma,
            "probability": None,
            "n": None,
        }
    )
    table = pd.DataFrame(rows)
    table.insert(0, "target", f"p({cal['phenomenon']}) of {cal['batch']} at {cal['speed_mps']} m/s")
    table.to_csv(sm.output.csv, index=False)


def sintered():
    """The sintered bed (thesis 3.1.4): Fig 3.11's classes for each variant of fouling.sintered_figure."""
    regs = {name: pf.sintered_regimes(frames[name]) for name in sm.params.sintered}
    rows = []
    for name, reg in regs.items():
        r = pf.sintered_ranges(reg)
        r.insert(0, "variant", name)
        rows.append(r)
    pd.concat(rows).to_csv(sm.output.csv, index=False)
    ff.plot_sintered(regs, dict(sm.params.sintered), sm.output.png)


def mechanisms():
    """The mechanism study of the powdery bed (fouling.mechanisms): every entry at the speeds its
    variants map (the configured study's ensembles at the same speeds)."""
    beds = {}
    for name in frames:
        found = sorted(Path(sm.input[name]).parent.glob("beds/*/summary.json"))
        beds[name] = json.loads(found[0].read_text()) if found else {}
    table = pf.mechanisms(frames, beds, dict(sm.params.labels), set(sm.params.sintered), speeds=sm.params.speeds)
    table.to_csv(sm.output.csv, index=False)
    ff.plot_mechanisms(table, sm.output.png)


def single_contact():
    """The single contact: one row per law, batch and contact; e(v) with the regime boundaries."""
    summaries = [json.loads(Path(p).read_text()) for p in sm.input]
    table = pf.single_contact_table(summaries)
    table.to_csv(sm.output.csv, index=False)
    ff.plot_single_contact(summaries, sm.output.png)


{
    "fouling_single_contact": single_contact,
    "fouling_mechanisms": mechanisms,
    "fouling_regimes": regimes,
    "fouling_ranges": ranges,
    "fouling_removal_energy": removal_energy,
    "fouling_variants": variants,
    "fouling_calibration": calibration,
    "fouling_sintered": sintered,
}[sm.rule]()
