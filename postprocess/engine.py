"""Writing deck includes and running LIGGGHTS.

A run happens in a fresh temporary directory beside its destination; only a
run that finished is moved into place, so a failed or interrupted run leaves
nothing half-written behind.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from .materials import InputError, Material

ROOT = Path(__file__).resolve().parent.parent
DECKS = ROOT / "liggghts_inputs"
ENGINE = ROOT / "build" / "bin" / "liggghts"

#: atom types of the single-collision decks: sphere 1, sphere 2, wall
N_TYPES = 3


def engine_path() -> Path:
    """The built engine, or a clear error naming the command that builds it."""
    exe = Path(os.environ.get("BED_IMPACT_LIGGGHTS", ENGINE))
    if not (exe.exists() and os.access(exe, os.X_OK)):
        raise FileNotFoundError(f"LIGGGHTS engine not found at {exe}: run `make engine` first")
    return exe


def _fmt(x: float) -> str:
    return repr(float(x))


def materials_include(types: list[Material], mu: list[list[float]], restitution: float) -> str:
    """The `fix property/global` lines for atom types 1..n (SPEC 1 mixing rules).

    ``mu[i][j]`` is the friction coefficient of the type pair; the per-type
    properties go in as they are and the engine mixes them (E*, min sigma_y,
    Gamma = 2 sqrt(gamma_i gamma_j)). ``restitution`` is for stock laws only.
    """
    n = len(types)
    if not 0.0 < restitution <= 1.0:
        raise InputError(f"stock_restitution = {restitution}: must lie in (0, 1]")
    lines = [f"# material properties of atom types 1..{n}: " + ", ".join(m.name for m in types)]

    def per_type(prop: str, attr: str):
        vals = " ".join(_fmt(getattr(m, attr)) for m in types)
        lines.append(f"fix mat_{prop} all property/global {prop} peratomtype {vals}")

    per_type("youngsModulus", "E")
    per_type("poissonsRatio", "nu")
    per_type("yieldStress", "sigma_y")
    per_type("surfaceFreeEnergy", "gamma")
    lines.append(f"fix mat_coefficientFriction all property/global coefficientFriction peratomtypepair {n} "
                 + " ".join(_fmt(mu[i][j]) for i in range(n) for j in range(n)))
    lines.append(f"fix mat_coefficientRestitution all property/global coefficientRestitution peratomtypepair {n} "
                 + " ".join([_fmt(restitution)] * (n * n)))
    return "\n".join(lines) + "\n"


def run_deck(deck: str, variables: dict[str, object], files: dict[str, str], dest: Path,
             log_name: str = "log.liggghts") -> Path:
    """Run ``liggghts_inputs/<deck>`` with ``-var`` overrides and move the run to ``dest``.

    Parameters
    ----------
    deck : str        deck file name inside liggghts_inputs/
    variables : dict  deck variables; ``{run}`` in a value stands for the run directory,
                      and ``out`` is set to it
    files : dict      extra files written into the run directory (name -> text)
    dest : Path       final directory; replaced only when the run succeeded
    """
    exe = engine_path()
    dest = Path(dest).resolve()
    dest.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{dest.name}.tmp-", dir=dest.parent))
    try:
        for name, text in files.items():
            (work / name).write_text(text)
        args = [str(exe), "-echo", "none", "-screen", str(work / "screen.txt"),
                "-log", str(work / log_name), "-in", str(DECKS / deck)]
        for k, v in {**variables, "out": "{run}"}.items():
            args += ["-var", k, str(v).replace("{run}", str(work))]
        (work / "command.txt").write_text(" ".join(args) + "\n")
        proc = subprocess.run(args, cwd=DECKS, capture_output=True, text=True)
        if proc.returncode != 0:
            tail = ""
            for name in ("screen.txt", log_name):  # the error line is in one of them
                if (work / name).exists():
                    lines = (work / name).read_text(errors="replace").splitlines()
                    if lines:
                        tail = "\n".join(lines[-15:])
                        break
            raise RuntimeError(f"LIGGGHTS failed on {deck} (exit {proc.returncode}):\n{tail}\n{proc.stderr[-2000:]}")
        if dest.exists():
            shutil.rmtree(dest)
        work.rename(dest)
        return dest
    finally:
        if work.exists():
            shutil.rmtree(work, ignore_errors=True)
