"""Reader of LIGGGHTS/LAMMPS `dump custom` text files.

:func:`read_dump` returns a :class:`Trajectory`: the time steps and, for every
column of the dump, an array of shape (n_frames, n_atoms) ordered by atom id.
Only dumps with a constant atom count are supported (the single-collision
decks); a dump that changes its atom count raises ``ValueError``.
"""

from __future__ import annotations

import gzip
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd


@dataclass
class Trajectory:
    steps: np.ndarray  #: time step numbers, shape (n_frames,)
    columns: dict[str, np.ndarray]  #: column name -> array (n_frames, n_atoms)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"dump has no column {name!r}; it has {sorted(self.columns)}") from None

    @property
    def n_atoms(self) -> int:
        return self.columns["id"].shape[1]

    def vector(self, prefix: str) -> np.ndarray:
        """Stack e.g. 'v' -> (vx, vy, vz) into shape (n_frames, n_atoms, 3)."""
        names = {"x": ("x", "y", "z"), "omega": ("omegax", "omegay", "omegaz")}.get(
            prefix, (prefix + "x", prefix + "y", prefix + "z")
        )
        return np.stack([self[n] for n in names], axis=-1)


def dump_file(run_dir: str | Path, name: str) -> Path:
    """The dump ``name`` (e.g. ``dump.incident``) of a run directory: as the launcher stores it,
    gzipped (``name.gz``), or as LIGGGHTS wrote it. A missing dump is a clear error."""
    run_dir = Path(run_dir)
    for path in (run_dir / f"{name}.gz", run_dir / name):
        if path.exists():
            return path
    raise FileNotFoundError(f"{run_dir}: no {name} (or {name}.gz) in this run directory")


def run_dump(summary_path: str | Path, name: str) -> Path:
    """The dump ``name`` of the run a summary was made from (``<summary dir>/run/``)."""
    return dump_file(Path(summary_path).parent / "run", name)


def _read_text(path: Path) -> str:
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt") as fh:
        return fh.read()


def read_local_dump(path: str | Path) -> pd.DataFrame:
    """Every frame of a LIGGGHTS `dump local` file (plain or gzipped): one row per entry, a ``step``
    column and one column per dumped quantity, named as in the file's ITEM: ENTRIES header (e.g.
    ``c_pairs[4]``)."""
    lines = _read_text(Path(path)).splitlines()
    frames, names, i = [], None, 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[i + 1]), int(lines[i + 3])
            header = lines[i + 8]
            if not header.startswith("ITEM: ENTRIES"):
                raise ValueError(f"{path}: line {i + 9} should be 'ITEM: ENTRIES ...', found {header!r}")
            names = header.split()[2:]
            rows = [line.split() for line in lines[i + 9 : i + 9 + n]]
            data = np.array(rows, dtype=float).reshape(n, len(names))
            frames.append(pd.DataFrame(data, columns=names).assign(step=step))
            i += 9 + n
        else:
            i += 1
    if not frames:
        return pd.DataFrame(columns=["step"] + (names or []))
    return pd.concat(frames, ignore_index=True)


def read_dump(path: str | Path) -> Trajectory:
    path = Path(path)
    lines = _read_text(path).splitlines()
    if not lines or not lines[0].startswith("ITEM: TIMESTEP"):
        raise ValueError(f"{path}: not a LAMMPS/LIGGGHTS text dump (no 'ITEM: TIMESTEP' at the top)")
    n_atoms = int(lines[3])
    header = lines[8]
    if not header.startswith("ITEM: ATOMS"):
        raise ValueError(f"{path}: line 9 should be 'ITEM: ATOMS ...', found {header!r}")
    names = header.split()[2:]
    frame_len = 9 + n_atoms
    if len(lines) % frame_len != 0:
        raise ValueError(
            f"{path}: {len(lines)} lines is not a whole number of {n_atoms}-atom frames "
            "(truncated dump, or the atom count changed)"
        )
    n_frames = len(lines) // frame_len
    steps = np.array([int(lines[f * frame_len + 1]) for f in range(n_frames)])
    rows = [lines[f * frame_len + 9 + a] for f in range(n_frames) for a in range(n_atoms)]
    data = np.array(" ".join(rows).split(), dtype=float).reshape(n_frames, n_atoms, len(names))
    order = np.argsort(data[0, :, names.index("id")]) if "id" in names else np.arange(n_atoms)
    data = data[:, order, :]
    return Trajectory(steps=steps, columns={n: data[:, :, i] for i, n in enumerate(names)})
