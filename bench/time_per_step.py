"""Time per step of the thesis law against stock Hertz on a ~400-particle resting bed.

    .venv/bin/python bench/time_per_step.py [--steps 100000] [--repeats 10]

Runs liggghts_inputs/in.bench_stack (20 x 20 nylon spheres, every one in contact,
perspex walls) with each law, alternating in ABBA order, and compares LIGGGHTS's own "Loop time"
of the fastest run of each (identical runs spread by tens of percent on a shared machine).
Target: gaebler <= 1.10 x hertz. Writes results/bench/time_per_step.json.
"""

import argparse
import json
import re
import statistics
import subprocess
import tempfile
from pathlib import Path

from liggghts_inputs.config import Settings, load
from liggghts_inputs.engine.includes import materials_include
from liggghts_inputs.engine.launch import DECKS, engine_path

ROOT = Path(__file__).resolve().parent.parent

LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def loop_time(law, steps, materials, work):
    log = work / f"log.{law}"
    subprocess.run(
        [
            str(engine_path()),
            "-in",
            str(DECKS / "in.bench_stack"),
            "-echo",
            "none",
            "-screen",
            "none",
            "-log",
            str(log),
            "-var",
            "law",
            law,
            "-var",
            "nsteps",
            str(steps),
            "-var",
            "materials",
            str(materials),
            "-var",
            "out",
            str(work),
        ],
        cwd=DECKS,
        check=True,
    )
    m = LOOP.search(log.read_text())
    return float(m.group(1)), int(m.group(4))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=100000)
    ap.add_argument("--repeats", type=int, default=10)
    args = ap.parse_args()
    s = Settings(load())
    types = [s.materials["nylon"], s.materials["nylon"], s.materials["perspex"]]
    mu = [[min(a.mu, b.mu) for b in types] for a in types]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        mats = work / "materials.in"
        mats.write_text(materials_include(types, mu, 1.0))
        times = {"gaebler": [], "hertz": []}
        for i in range(args.repeats):
            for law in ("gaebler", "hertz") if i % 2 == 0 else ("hertz", "gaebler"):  # ABBA: no order bias
                t, n_atoms = loop_time(law, args.steps, mats, work)
                times[law].append(t)
    # identical runs on this (shared, virtual) machine spread by tens of percent: the fastest run of
    # each law is the one least disturbed, so the ratio of the minima is the estimate (as timeit
    # advises); the medians are kept beside it
    best = {law: min(v) for law, v in times.items()}
    med = {law: statistics.median(v) for law, v in times.items()}
    res = {
        "atoms": n_atoms,
        "steps": args.steps,
        "repeats": args.repeats,
        "loop_time_s": times,
        "us_per_step": {law: 1e6 * t / args.steps for law, t in best.items()},
        "us_per_step_median": {law: 1e6 * t / args.steps for law, t in med.items()},
        "spread_max_over_min": {law: max(v) / min(v) for law, v in times.items()},
        "ratio_gaebler_to_hertz": best["gaebler"] / best["hertz"],
        "ratio_of_medians": med["gaebler"] / med["hertz"],
        "target_ratio": 1.10,
    }
    out = ROOT / "results" / "bench" / "time_per_step.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2) + "\n")
    print(
        f"{n_atoms} atoms, {args.steps} steps, fastest of {args.repeats}: "
        f"gaebler {res['us_per_step']['gaebler']:.2f} us/step, hertz {res['us_per_step']['hertz']:.2f} us/step, "
        f"ratio {res['ratio_gaebler_to_hertz']:.3f} (target <= 1.10); ratio of medians "
        f"{res['ratio_of_medians']:.3f}; spread of identical runs up to "
        f"{max(res['spread_max_over_min'].values()):.2f}x"
    )


if __name__ == "__main__":
    main()
