"""Beds grown by deposition (:class:`DepositedBed`): a fouling layer as impaction builds it, each
particle fixed where it first touches the layer (hit and stick), then settled under the contact law.

The growth is Vold's ballistic deposition (M. J. Vold, J. Colloid Sci. 14, 168, 1959; P. Meakin and R.
Jullien, J. Physique 48, 1651, 1987): particles arrive one at a time, straight down over a random point
of the periodic cell, and stop at their first contact, with the plate or with a particle already
there. What a fast adhesive particle does on arrival (it sticks; thesis 3.1.3: the small ones stick,
and the DEM of this package finds every incident of the powdery bed sticking) is the limit the model
takes; no rearrangement follows. The layer is open, its solid fraction about 0.15 in the bulk and most
particles held by the one or two contacts they landed on, where the fouling study's poured bed
(``liggghts_inputs/beds/poured.py``) packs to 0.60 with three contacts a particle: docs/fouling.md,
"What makes a bed give the incident back".
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from liggghts_inputs.beds.poured import PouredBed
from liggghts_inputs.physics.materials import InputError

#: each new contact's overlap at placement, in mean diameters: the settling's contact must exist
#: (LIGGGHTS sees a contact only at a positive overlap) and start on the elastic part of the law's
#: curve (bronze's elastic limit at 29 um is about 2.6e-5 d)
DEPOSITION_OVERLAP = 1.0e-5


@dataclass(frozen=True)
class DepositedBed(PouredBed):
    """A periodic bed of ``particles`` spheres grown by ballistic deposition (hit and stick) with the
    size distribution and seed of a :class:`PouredBed` (its pour settings are not used): each
    particle's diameter drawn from the classes (equal number fractions), its path straight down over
    a uniformly random point of the cell, its place the highest at which it touches the plate or a
    particle already placed, with an overlap of ``overlap`` mean diameters (the contact the settling
    starts from). Then settled as any bed (``in.bed_settle``: damped, then free).

    Name: ``<material>-deposited<particles>-<width>x<depth>[-sd<s>][-seed<k>]-periodic[-on-<bottom>]``.
    """

    overlap: float = DEPOSITION_OVERLAP

    def __post_init__(self):
        super().__post_init__()
        where = f"bed {self.label}"
        if self.container != "periodic":
            raise InputError(
                f"{where}: a deposited bed grows in a periodic cell (its particles stick where they land: "
                f"side walls would hold them), not in container {self.container!r}"
            )
        if not (math.isfinite(self.overlap) and 0.0 < self.overlap <= 1.0e-3):
            raise InputError(
                f"{where}: overlap = {self.overlap}: a deposited particle's contact overlap must lie in "
                "(0, 1e-3] mean diameters (a contact the settling sees, on the elastic part of the law)"
            )

    @property
    def label(self) -> str:
        return super().label.replace("-poured", "-deposited", 1)

    @property
    def stacking(self) -> str:
        return "deposited"

    @property
    def deposition(self) -> dict:
        """What the bed's run record says of how it was made (instead of a pour's settings)."""
        return {
            "model": "ballistic deposition, hit and stick (Vold 1959): straight down over a random point",
            "overlap_d": self.overlap,
            "diameters_m": self.diameters(),
            "seed": self.seed,
            "solid_fraction_built": self.built_solid_fraction,
            "top_m": self.top_z,
        }

    def grown(self) -> np.ndarray:
        """The placed particles, in arrival order: rows (x, y, z, d) [m]."""
        return _grow(
            self.particles,
            tuple(self.diameters()),
            self.box(),
            self.overlap * self.d,
            self.seed,
        ).copy()

    @property
    def top_z(self) -> float:
        """The highest particle's top [m] (the box and the impacts' start lie above it)."""
        g = self.grown()
        return float(np.max(g[:, 2] + 0.5 * g[:, 3]))

    @property
    def built_solid_fraction(self) -> float:
        """The particles' volume over the cell's up to the highest top, as built."""
        g = self.grown()
        xlo, xhi, ylo, yhi = self.box()
        return float(np.sum(math.pi / 6.0 * g[:, 3] ** 3) / ((xhi - xlo) * (yhi - ylo) * self.top_z))

    def create_atoms_include(self, atom_type: int = 1, **pour) -> str:
        """LIGGGHTS commands placing the grown particles (one ``create_atoms single`` and one ``set
        atom`` each: the bed's atoms are created first, ids 1..n); the pour's settings are not used."""
        g = self.grown()
        lines = [
            f"# {self.label}: {self.particles} particles of {self.material.name} grown by ballistic "
            f"deposition (hit and stick, seed {self.seed}), diameters N({self.d!r}, {self.size_sd * self.d!r}) "
            f"in {len(self.diameters())} classes, each contact at an overlap of {self.overlap!r} d"
        ]
        lines += [
            f"create_atoms {atom_type} single {float(x)!r} {float(y)!r} {float(z)!r} units box" for x, y, z, _ in g
        ]
        lines.append(f"set type {atom_type} density {self.material.rho!r}")
        lines += [f"set atom {i + 1} diameter {float(d)!r}" for i, d in enumerate(g[:, 3])]
        return "\n".join(lines) + "\n"


@functools.lru_cache(maxsize=16)
def _grow(n: int, diameters: tuple, box: tuple, overlap: float, seed: int) -> np.ndarray:
    """Ballistic deposition in the periodic cell ``box`` (xlo, xhi, ylo, yhi) onto the plate z = 0."""
    rng = np.random.default_rng([seed, 20070])  # (a stream of its own, apart from the pour's seeds)
    xlo, xhi, ylo, yhi = box
    lx, ly = xhi - xlo, yhi - ylo
    d = rng.choice(np.asarray(diameters, dtype=float), size=n)
    xy = np.column_stack([rng.uniform(xlo, xhi, n), rng.uniform(ylo, yhi, n)])
    out = np.empty((n, 4))
    for i in range(n):
        x, y = xy[i]
        r = 0.5 * d[i]
        z = r - overlap  # on the plate
        if i:
            dx = out[:i, 0] - x
            dy = out[:i, 1] - y
            dx -= lx * np.round(dx / lx)  # the nearest periodic image
            dy -= ly * np.round(dy / ly)
            reach = r + 0.5 * out[:i, 3] - overlap  # centre distance at the stated overlap
            rho2 = dx * dx + dy * dy
            hit = rho2 < reach * reach
            if hit.any():
                # the upper of the two heights at which the path meets each particle in reach
                z = max(z, float(np.max(out[:i, 2][hit] + np.sqrt(reach[hit] ** 2 - rho2[hit]))))
        out[i] = x, y, z, d[i]
    return out
