#!/usr/bin/env python3
"""Run a finished run of the results tree again by hand, in a directory of your own.

    .venv/bin/python tools/rerun.py results/fouling/main/impacts/w12/b1/v0.5/k1/run /tmp/again
    .venv/bin/python tools/rerun.py RUN_DIR OUT -var t_max 1e-4     # a deck variable changed
    .venv/bin/python tools/rerun.py RUN_DIR OUT --print            # write the includes, print the command

A finished run keeps its command and the text of every include it read in ``run.json["inputs"]``
(liggghts_inputs/engine/launch.py). This writes the includes into OUT and runs the recorded command with OUT
for the run directory, on one rank, with this checkout's engine and decks; a ``-var NAME VALUE`` replaces the
recorded value of NAME (LIGGGHTS keeps the first value given for an index variable). The engine's
outputs (log.liggghts, dumps, the lines the deck prints) land in OUT, uncompressed, as LIGGGHTS writes
them. A run that restarts from a settled bed gets that bed's restart, decompressed, from where the results
tree keeps it (``run.json["staged"]``).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

from liggghts_inputs.engine.launch import DECKS, engine_env, engine_path, stage_files

ROOT = Path(__file__).resolve().parents[1]


def command(record: dict, out: Path, overrides: dict[str, str]) -> list[str]:
    """The recorded command for run directory ``out``: this checkout's engine and decks, overrides applied."""
    args = [a.replace("{run}", str(out)) for a in record["inputs"]["command"]]
    i = args.index("-in")
    args[i + 1] = str(DECKS / record["deck"])
    args = [str(engine_path())] + args[args.index("-echo") :]  # serial: no launcher
    # a run on several ranks recorded its processor grid; one rank takes any
    overrides = {**{k: "*" for k in ("px", "py", "pz") if k in record.get("variables", {})}, **overrides}
    for name, value in overrides.items():
        for k in range(len(args) - 2):
            if args[k] == "-var" and args[k + 1] == name:
                args[k + 2] = value
                break
        else:
            args += ["-var", name, value]
    return args


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path, help="a finished run directory (it holds run.json)")
    ap.add_argument("out", type=Path, help="the directory to run in (created)")
    ap.add_argument("--print", action="store_true", help="write the includes and print the command only")
    args, rest = ap.parse_known_args(argv)
    overrides = {}
    while rest:
        if len(rest) < 3 or rest[0] != "-var":
            ap.error(f"unexpected arguments {rest}: give deck variables as -var NAME VALUE")
        overrides[rest[1]] = rest[2]
        rest = rest[3:]
    record_path = args.run_dir / "run.json"
    if not record_path.exists():
        ap.error(f"{args.run_dir}: no run.json (not a finished run directory)")
    record = json.loads(record_path.read_text())
    if "inputs" not in record:
        ap.error(f"{record_path}: records no inputs (a run from before the inputs were kept in run.json)")
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    for name, text in record["inputs"]["files"].items():
        (out / name).write_text(text)
    stage_files(out, record.get("staged", {}))  # a settled bed's gzipped restart, decompressed
    cmd = command(record, out, overrides)
    if args.print:
        print(" ".join(cmd))
        return 0
    print(f"[rerun] {record['deck']} in {out} ({len(record['inputs']['files'])} includes written)", file=sys.stderr)
    return subprocess.run(cmd, env=engine_env(1), cwd=DECKS).returncode


if __name__ == "__main__":
    sys.exit(main())
