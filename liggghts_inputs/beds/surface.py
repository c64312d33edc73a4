"""Where an incident first touches a settled bed's surface (poured beds, whose surface is random).

The impact's plan needs the settled bed's geometry, as it needs the bed's restart: both are what
the settling run wrote. :func:`settled_spheres` reads the centres and radii of the bed particles
from its ``dump.settled`` (one frame, gzipped as the launcher stores it); :func:`first_touch` finds
the particle an incident coming straight down over (x, y) touches first, the height of its centre
then, and the local impact angle (thesis Fig 3.16: 90 deg is centre-on, the normal vertical).
"""

from __future__ import annotations

import gzip
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from liggghts_inputs.physics.materials import InputError


@dataclass(frozen=True)
class Touch:
    """The first contact of an incident coming straight down: the touched particle (atom id),
    the incident's centre then (x, y, z) [m], and the local impact angle alpha [deg]."""

    atom_id: int
    x: float
    y: float
    z: float
    alpha_deg: float


def settled_spheres(bed_run: Path, atom_type: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(ids, centres (n, 3), radii) of the atoms of ``atom_type`` in a settled bed's run directory."""
    path = Path(bed_run) / "dump.settled.gz"
    if not path.exists():
        path = Path(bed_run) / "dump.settled"
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt") as fh:
        lines = fh.read().splitlines()
    names = lines[8].split()[2:]
    data = np.array([line.split() for line in lines[9 : 9 + int(lines[3])]], dtype=float)
    col = {n: data[:, i] for i, n in enumerate(names)}
    keep = col["type"] == atom_type
    centres = np.column_stack([col["x"], col["y"], col["z"]])[keep]
    return col["id"][keep].astype(int), centres, col["radius"][keep]


def first_touch(
    ids, centres, radii, x: float, y: float, r_inc: float, period: tuple[float | None, float | None] = (None, None)
) -> Touch:
    """The first bed particle an incident sphere of radius ``r_inc`` coming straight down over
    (x, y) touches; ``period``: the periodic cell lengths in x and y (None: walls)."""
    dx, dy = centres[:, 0] - x, centres[:, 1] - y
    if period[0]:
        dx -= period[0] * np.round(dx / period[0])
    if period[1]:
        dy -= period[1] * np.round(dy / period[1])
    reach = radii + r_inc
    s2 = dx * dx + dy * dy
    under = s2 < reach * reach
    if not under.any():
        raise InputError(f"no bed particle under ({x:.6g}, {y:.6g}): the incident would fall onto the bottom")
    z_touch = np.where(under, centres[:, 2] + np.sqrt(np.clip(reach * reach - s2, 0.0, None)), -np.inf)
    k = int(np.argmax(z_touch))
    alpha = math.degrees(math.asin(min(1.0, (z_touch[k] - centres[k, 2]) / reach[k])))
    return Touch(int(ids[k]), float(x), float(y), float(z_touch[k]), alpha)
