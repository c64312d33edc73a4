"""The configuration at tiny settings: every figure and table rule of `make figures` and `make studies`
builds from it in a minute or two (tests/test_every_target.py).

The same study with the smallest beds (5 particles wide, a 4 x 4 x 3 box bed, micron beds of 100
particles), one or two speeds, one case and two members per ensemble, and of the gap ledger and the
fouling variants one entry of each kind (an entry that changes the impacts, the beds, the imperfect
beds; a calibration pair, the reference, a sintered bed; of the mechanism study an elastic bed and a
sintered bed, and one batch's single contact under thornton_ning; of the bed-history study one
pressed bed and a calibration plane of one point; the main map's edges located to half the speed).
Snakemake merges a --configfile overlay key by key into the config and cannot remove an entry, so the
test writes this, in its three parts, as the workflow copy's config/config.yaml, ledger.yaml and
fouling.yaml.
"""

from __future__ import annotations

import copy

LEDGER_ENTRIES = ("reference", "mu0", "touching", "imperfect")
FOULING_VARIANTS = (
    "gamma0005",
    "gamma001",
    "reference",
    "sintered",
    "sintered_top",
    "powdery52",
    "elastic_bed",
    "sintered_mech",
    "pressed3k",
)
MICRON_BED = {"particles": 100, "width": 7}


def tiny_config(cfg: dict) -> dict:
    c = copy.deepcopy(cfg)
    c["collisions"].update(speeds=[2], restitution_speeds=[1, 2], energy_speeds=[1.5, 10])
    c["beds"]["width"] = 5
    c["impacts"].update(cases=[1], speeds=[4.5])
    c["figures"]["positions"]["cases"] = [1]
    # (from the narrow bed the incident rebounds higher and would leave the container within 88 ms)
    c["sequences"]["positions"].update(every=4.0e-3, until=8.0e-3)
    c["figures"]["regions"]["speeds_9_layers"] = [4.5]
    c["figures"]["regions"]["layers_at"]["v"] = 4.5
    c["figures"]["bed3d"]["bed"] = "nylon-4x4x3"
    c["bottom"]["bare"]["speeds"] = [2]
    c["bottom"]["compliant"]["bottoms"] = ["perspex", "bottom_E1e6"]
    c["comparison"].update(restitution_speeds=[2], extra_bed_speeds=[], table_speeds=[4.5])
    c["oblique"]["angles"] = [10, 45]
    c["studies"]["friction"].update(layers=[5], speeds=[4.5])
    led = c["ledger"]
    led.update(cases=[1], speeds=[1, 4.5])
    led["entries"] = {k: led["entries"][k] for k in LEDGER_ENTRIES}
    for e in led["entries"].values():
        e.pop("speeds", None)
    led["entries"]["imperfect"]["set"]["beds"]["imperfect"]["seeds"] = [1, 2]
    f = c["fouling"]
    f["beds"] = {"w12": dict(MICRON_BED)}
    f.update(ensemble=2, speeds={"min": 0.3, "max": 1.0, "n": 2})
    f["calibration"]["variants"] = ["gamma0005", "gamma001"]
    f["variants"] = {k: f["variants"][k] for k in FOULING_VARIANTS}
    f["mechanisms"] = {
        "entries": ["main", "elastic_bed", "sintered_mech"],
        "maps": ["elastic_bed"],
        "sintered": ["sintered_mech"],
        "single_contact": {"laws": ["thornton_ning"], "batches": ["b2"], "rel": 0.25, "grid_points": 3},
    }
    # the calibration plane: one point (pressed3k's bed), the calibration batch at its three speeds
    plane = f["history"]["plane"]
    plane.update(gamma=[1.0], stress=[3000.0], press={})
    plane["batches"] = {plane["calibrate"]: {**plane["batches"][plane["calibrate"]], "ensemble": 1}}
    f["history"] = {"entries": ["main", "pressed3k"], "speeds": [0.53], "plane": plane, "best": "pressed3k"}
    f["kernel"].update(bootstrap=10, draws=200)
    # the edges of the main map's two speeds (0.3, 1 m/s) to half the speed: one bisection step
    f["edges"] = {"variants": ["main"], "kinds": ["removal_onset", "bounce_low"], "width": 0.5}
    for v in f["variants"].values():
        fs = v["set"].get("fouling", {})
        for bed in fs.get("beds", {}).values():
            bed.update(MICRON_BED)
        if "speeds" in fs:
            fs["speeds"] = [0.53] if isinstance(fs["speeds"], list) else {"min": 0.3, "max": 1.0, "n": 2}
    return c
