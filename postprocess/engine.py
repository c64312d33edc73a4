"""Writing deck includes and running LIGGGHTS.

A run happens in a fresh temporary directory beside its destination; only a
run that finished is moved into place, so a failed or interrupted run leaves
nothing half-written behind.
"""
from __future__ import annotations

import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from .materials import YIELD_PRESSURE_FACTOR, InputError, Material

ROOT = Path(__file__).resolve().parent.parent
DECKS = ROOT / "liggghts_inputs"
ENGINE = ROOT / "build" / "bin" / "liggghts"

#: atom types of the single-collision decks: sphere 1, sphere 2, wall
N_TYPES = 3


class EngineFailure(RuntimeError):
    """LIGGGHTS stopped with an error or a crash; ``run_dir`` holds the failed run when it was kept."""

    def __init__(self, message: str, run_dir: Path | None = None):
        super().__init__(message)
        self.run_dir = run_dir


def engine_path() -> Path:
    """The built engine, or a clear error naming the command that builds it."""
    exe = Path(os.environ.get("BED_IMPACT_LIGGGHTS", ENGINE))
    if not (exe.exists() and os.access(exe, os.X_OK)):
        raise FileNotFoundError(f"LIGGGHTS engine not found at {exe}: run `make engine` first")
    return exe


def _fmt(x: float) -> str:
    return repr(float(x))


def restitution_matrix(restitution, n: int) -> list[list[float]]:
    """A coefficient of restitution per type pair, from one number or an n x n matrix; each in (0, 1]."""
    if isinstance(restitution, (int, float)):
        mat = [[float(restitution)] * n for _ in range(n)]
    else:
        mat = [[float(x) for x in row] for row in restitution]
        if len(mat) != n or any(len(r) != n for r in mat):
            raise InputError(f"restitution: need a {n}x{n} matrix of type pairs")
    for row in mat:
        for e in row:
            if not 0.0 < e <= 1.0:
                raise InputError(f"restitution = {e}: a coefficient of restitution must lie in (0, 1]")
    return mat


def tn_yield_ratio(m: Material) -> float:
    """thornton_ning's per-type yield radius ratio a_y / R_i that puts its first yield at the thesis's
    y = 1.59 sigma_y for two spheres of this material: a_y = pi R* y / (2 E*), R* = R_i/2,
    E* = E / (2 (1 - nu^2)) (Thornton & Ning without adhesion), so a_y / R_i = pi y / (4 E*)."""
    estar = m.E / (2.0 * (1.0 - m.nu ** 2))
    return math.pi * YIELD_PRESSURE_FACTOR * m.sigma_y / (4.0 * estar)


def materials_include(types: list[Material], mu: list[list[float]], restitution=1.0,
                      characteristic_velocity: float = 4.5) -> str:
    """The `fix property/global` lines for atom types 1..n, for every law the decks can run.

    Per type: youngsModulus, poissonsRatio, yieldStress, surfaceFreeEnergy (the thesis law mixes
    them: E*, min sigma_y, Gamma = 2 sqrt(gamma_i gamma_j)) and thornton_ning's
    coefficientYieldRatio (:func:`tn_yield_ratio`). Per type pair: coefficientFriction ``mu``,
    coefficientRestitution (stock laws: one number or a matrix) and surfaceEnergy = Gamma
    (thornton_ning's pull-off 1.5 pi R* gamma_s is then the thesis's). Scalar:
    characteristicVelocity (stock hooke's stiffness) [m/s].
    """
    n = len(types)
    e = restitution_matrix(restitution, n)
    lines = [f"# material properties of atom types 1..{n}: " + ", ".join(m.name for m in types)]

    def per_type(prop: str, values):
        lines.append(f"fix mat_{prop} all property/global {prop} peratomtype " + " ".join(_fmt(v) for v in values))

    def per_pair(prop: str, matrix):
        lines.append(f"fix mat_{prop} all property/global {prop} peratomtypepair {n} "
                     + " ".join(_fmt(matrix[i][j]) for i in range(n) for j in range(n)))

    per_type("youngsModulus", [m.E for m in types])
    per_type("poissonsRatio", [m.nu for m in types])
    per_type("yieldStress", [m.sigma_y for m in types])
    per_type("surfaceFreeEnergy", [m.gamma for m in types])
    per_pair("coefficientFriction", mu)
    per_pair("coefficientRestitution", e)
    per_pair("surfaceEnergy", [[2.0 * math.sqrt(a.gamma * b.gamma) for b in types] for a in types])
    per_type("coefficientYieldRatio", [tn_yield_ratio(m) for m in types])
    lines.append(f"fix mat_characteristicVelocity all property/global characteristicVelocity scalar "
                 f"{_fmt(characteristic_velocity)}")
    return "\n".join(lines) + "\n"


def run_deck(deck: str, variables: dict[str, object], files: dict[str, str], dest: Path,
             log_name: str = "log.liggghts", keep_failed: bool = False) -> Path:
    """Run ``liggghts_inputs/<deck>`` with ``-var`` overrides and move the run to ``dest``.

    Parameters
    ----------
    deck : str        deck file name inside liggghts_inputs/
    variables : dict  deck variables; ``{run}`` in a value stands for the run directory,
                      and ``out`` is set to it
    files : dict      extra files written into the run directory (name -> text)
    dest : Path       final directory; replaced only when the run succeeded, or, with
                      ``keep_failed``, by the failed run too (then :class:`EngineFailure` names it)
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
            message = f"LIGGGHTS failed on {deck} (exit {proc.returncode}):\n{tail}\n{proc.stderr[-2000:]}"
            if keep_failed:
                if dest.exists():
                    shutil.rmtree(dest)
                work.rename(dest)
                raise EngineFailure(message, dest)
            raise EngineFailure(message)
        if dest.exists():
            shutil.rmtree(dest)
        work.rename(dest)
        return dest
    finally:
        if work.exists():
            shutil.rmtree(work, ignore_errors=True)
