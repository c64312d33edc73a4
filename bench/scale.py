"""Speed at scale: time per particle-step, memory per particle and the 2-rank speed-up of the contact
laws on three-dimensional beds of about 4 000, 40 000 and 100 000 spheres.

    .venv/bin/python bench/scale.py [--steps 300] [--sizes 16x16x16 34x34x35 47x47x45] [--ranks 1 2]
                                    [--laws gaebler hertz] [--sort 1000] [--repeats 5] [--order lattice]

Each bed is a hexagonal close packed nylon lattice of the builder (liggghts_inputs.beds), compressed by
1e-3 of a diameter so that every sphere touches its twelve neighbours (and the walls), in a perspex
box under gravity (liggghts_inputs/in.bench_bed, read as a LIGGGHTS data file). LIGGGHTS's own
"Loop time" and "Memory usage per processor" are read from its log; on 2 ranks the bed is cut in
columns (Bed.processor_grid). Targets: the per particle-step cost grows by at most 10 % from 4 000
to 100 000 spheres, 2 ranks at 40 000 spheres are >= 1.6 times as fast as one, the thesis law costs
<= 1.10 times stock Hertz at every size. Writes results/bench/scale.json.

What the growth is made of (each run's log: LIGGGHTS's "Pair time" and its neighbour count): the
pair style's time per contact-step, the rest of the loop (integration, walls, gravity) per
particle-step, and the contacts per sphere, which grow with the bed (the 16 x 16 x 16 bed has more of
its spheres at the walls and the free surface, with fewer neighbours: 5.45 contacts a sphere
against 5.81 at 100 000). summary growth_* holds all three.

What the cost depends on (measured, thesis law, 1 rank, 300 steps of the 99 405-sphere bed): the
order of the atoms in memory, and LIGGGHTS's atom sorting, which puts them in the order of space at
the start of every run and every --sort steps. At random (--order random) without sorting (--sort 0)
the bed costs 2 423 ns per particle-step; sorted (--sort 1000, LIGGGHTS's default, which the bed
decks write out) 455, and every 100 steps 467, as the lattice's own order (layer by layer, row by
row: 474 sorted, 461 not). The sort at the run's start is what matters; a Morton order is no better
than the lattice's. Identical runs on a shared machine spread by up to
+-15 %, more than the growth the target allows, hence the fastest of 5 interleaved runs.
"""

import argparse
import json
import os
import re
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from liggghts_inputs.beds import Bed
from liggghts_inputs.config import Settings, load
from liggghts_inputs.engine.includes import materials_include
from liggghts_inputs.engine.launch import DECKS, engine_command, engine_env

ROOT = Path(__file__).resolve().parent.parent

LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
MEMORY = re.compile(r"Memory usage per processor = ([0-9.eE+-]+) Mbytes")
PAIR = re.compile(r"Pair  time \(%\) = ([0-9.eE+-]+)")
NEIGHS = re.compile(r"Total # of neighbors = (\d+)")
SQUEEZE = 1.0e-3


def _morton(cells: np.ndarray) -> np.ndarray:
    """Morton (Z-order) keys of non-negative integer cells (n, 3): neighbours in space stay near
    one another in the order."""
    key = np.zeros(len(cells), dtype=np.int64)
    for bit in range(21):
        for k in range(3):
            key |= ((cells[:, k] >> bit) & 1).astype(np.int64) << (3 * bit + k)
    return key


def write_bed(bed: Bed, work: Path, order: str = "lattice") -> tuple[Path, Path]:
    """The bed, compressed by SQUEEZE, as a data file (atoms in lattice order, Morton order or at
    random), and its walls as an include."""
    c = 1.0 - SQUEEZE
    p = bed.positions() * c
    if order == "morton":
        p = p[np.argsort(_morton(np.floor(p / bed.d).astype(np.int64)), kind="stable")]
    elif order == "random":
        p = p[np.random.default_rng(1).permutation(len(p))]
    d, rho = bed.d, bed.material.rho
    xlo, xhi, ylo, yhi = (float(v) * c for v in bed.box())
    zhi = 2.0 * float(p[:, 2].max()) + 2 * d
    lines = [
        f"{bed.label} compressed by {SQUEEZE} (bench/scale.py)",
        "",
        f"{len(p)} atoms",
        "4 atom types",
        "",
        f"{xlo - d!r} {xhi + d!r} xlo xhi",
        f"{ylo - d!r} {yhi + d!r} ylo yhi",
        f"{-d!r} {zhi!r} zlo zhi",
        "",
        "Atoms",
        "",
    ]
    lines += [f"{i + 1} 1 {d!r} {rho!r} {float(x)!r} {float(y)!r} {float(z)!r}" for i, (x, y, z) in enumerate(p)]
    data = work / f"{bed.label}-{order}.data"
    data.write_text("\n".join(lines) + "\n")
    walls = [w.fix().replace(f"plane {w.position!r}", f"plane {w.position * c!r}") for w in bed.walls()]
    container = work / f"{bed.label}-container.in"
    container.write_text("\n".join(walls) + "\n")
    return data, container


# long: one benchmark run: the bed, the deck, the timing and its record
def run(
    law: str, bed: Bed, data: Path, container: Path, materials: Path, steps: int, ranks: int, sort: int, work: Path
) -> dict:
    log = work / f"log.{bed.label}.{law}.{ranks}"
    px, py, pz = bed.processor_grid(ranks)
    args = engine_command(ranks) + [
        "-in",
        str(DECKS / "in.bench_bed"),
        "-echo",
        "none",
        "-screen",
        str(log) + ".screen",
        "-log",
        str(log),
    ]
    for k, v in {
        "law": law,
        "materials": materials,
        "data": data,
        "container": container,
        "d": bed.d,
        "dt": 1.0e-7,
        "nsteps": steps,
        "px": px,
        "py": py,
        "pz": pz,
        "sort": sort,
        "out": work,
    }.items():
        args += ["-var", k, str(v)]
    proc = subprocess.run(args, cwd=DECKS, env=engine_env(ranks), capture_output=True, text=True)
    text = log.read_text() if log.exists() else ""
    screen = Path(str(log) + ".screen")
    text += screen.read_text() if proc.returncode and screen.exists() else ""
    if proc.returncode != 0:
        raise RuntimeError(
            f"LIGGGHTS failed on {bed.label}, {law}, {ranks} rank(s):\n"
            + "\n".join(text.splitlines()[-8:])
            + proc.stderr[-1000:]
        )
    t, _, n_steps, atoms = LOOP.findall(text)[-1]
    mem = float(MEMORY.findall(text)[-1])
    atoms, n_steps, t = int(atoms), int(n_steps), float(t)
    # the pair style's share of the loop per neighbour pair (on one rank every pair is a contact
    # here: the next hcp shell lies beyond the skin), the rest (integration, walls) per sphere
    pair_s, pairs = float(PAIR.findall(text)[-1]), int(NEIGHS.findall(text)[-1])
    return {
        "law": law,
        "bed": bed.label,
        "ranks": ranks,
        "atoms": atoms,
        "steps": n_steps,
        "loop_s": t,
        "ns_per_particle_step": 1e9 * t / (atoms * n_steps),
        "pairs_per_particle": pairs / atoms,
        "pair_s": pair_s,
        "pair_ns_per_pair_step": 1e9 * pair_s / (pairs * n_steps),
        "other_ns_per_particle_step": 1e9 * (t - pair_s) / (atoms * n_steps),
        "memory_MB_per_rank": mem,
        "bytes_per_particle": mem * 1e6 * ranks / atoms,
    }


# long: the benchmark's arguments and its interleaved rounds over sizes, ranks and laws
def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--sizes", nargs="+", default=["16x16x16", "34x34x35", "47x47x45"])
    ap.add_argument("--ranks", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--laws", nargs="+", default=["gaebler", "hertz"])
    ap.add_argument("--sort", type=int, default=1000, help="atom sorting interval [steps] (0: off)")
    ap.add_argument("--repeats", type=int, default=5, help="runs of each, interleaved; the fastest counts")
    ap.add_argument(
        "--order",
        choices=("lattice", "morton", "random"),
        default="lattice",
        help="the atoms' order in memory at the start (lattice: layer by layer, row by row)",
    )
    ap.add_argument("--out", default=str(ROOT / "results" / "bench" / "scale.json"))
    args = ap.parse_args()
    s = Settings(load())
    nylon, perspex = s.materials["nylon"], s.materials["perspex"]
    types = [nylon, nylon, perspex, perspex]
    mu = [[min(a.mu, b.mu) for b in types] for a in types]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        materials = work / "materials.in"
        materials.write_text(materials_include(types, mu, 1.0))
        beds = []
        for size in args.sizes:
            w, dpt, layers = (int(x) for x in size.split("x"))
            bed = Bed(nylon, perspex, layers=layers, width=w, depth=dpt)
            beds.append((bed, *write_bed(bed, work, args.order)))
        # repeats interleaved over every size, rank count and law (identical runs on a shared machine
        # spread by tens of percent, and the machine's speed drifts over minutes: the fastest of each
        # is the least disturbed one, as timeit advises, and the sizes are compared in one window)
        results = {}
        for i in range(args.repeats):
            for bed, data, container in beds:
                for ranks in args.ranks:
                    for law in args.laws if i % 2 == 0 else args.laws[::-1]:
                        r = run(law, bed, data, container, materials, args.steps, ranks, args.sort, work)
                        results.setdefault((bed.label, law, ranks), []).append(r)
            print(f"round {i + 1} of {args.repeats} done", flush=True)
        for (label, law, ranks), runs in results.items():
            best = min(runs, key=lambda r: r["loop_s"])
            best["loop_s_all"] = [r["loop_s"] for r in runs]
            rows.append(best)
            print(
                f"{label} ({best['atoms']} spheres) {law} on {ranks} rank(s): "
                f"{best['ns_per_particle_step']:.1f} ns per particle-step (fastest of {len(runs)}; "
                f"{best['pairs_per_particle']:.3f} contacts per sphere, pair style "
                f"{best['pair_ns_per_pair_step']:.1f} ns per contact-step, the rest "
                f"{best['other_ns_per_particle_step']:.1f} ns per particle-step), "
                f"{best['bytes_per_particle']:.0f} B per particle",
                flush=True,
            )
    by = {(r["bed"], r["law"], r["ranks"]): r for r in rows}
    beds = list(dict.fromkeys(r["bed"] for r in rows))
    summary = {
        "steps": args.steps,
        "sort": args.sort,
        "order": args.order,
        "cores": os.cpu_count(),
        "runs": rows,
        "beds": {},
    }
    for b in beds:
        e = {}
        for law in args.laws:
            one, two = by.get((b, law, 1)), by.get((b, law, 2))
            if one and two:
                e[f"speedup_2_ranks_{law}"] = one["loop_s"] / two["loop_s"]
        if ("gaebler" in args.laws and "hertz" in args.laws) and (b, "gaebler", 1) in by and (b, "hertz", 1) in by:
            e["gaebler_over_hertz"] = by[(b, "gaebler", 1)]["loop_s"] / by[(b, "hertz", 1)]["loop_s"]
        summary["beds"][b] = e
    first, last = beds[0], beds[-1]
    for law in args.laws:
        if (first, law, 1) in by and (last, law, 1) in by:
            a, b = by[(first, law, 1)], by[(last, law, 1)]
            summary[f"growth_{law}"] = b["ns_per_particle_step"] / a["ns_per_particle_step"]
            # what the growth is made of: more contacts per sphere in a bigger bed (fewer of its
            # spheres at the surface and walls), and the cost of each contact
            summary[f"growth_contacts_per_sphere_{law}"] = b["pairs_per_particle"] / a["pairs_per_particle"]
            summary[f"growth_per_contact_{law}"] = b["pair_ns_per_pair_step"] / a["pair_ns_per_pair_step"]
            summary[f"growth_rest_per_sphere_{law}"] = b["other_ns_per_particle_step"] / a["other_ns_per_particle_step"]
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps({k: v for k, v in summary.items() if k != "runs"}, indent=2))


if __name__ == "__main__":
    main()
