"""The container a bed stands in: its walls (bottom, side walls, the quasi-2D container's front and
back walls), or periodic boundaries, and the LIGGGHTS includes of them (liggghts_inputs/beds/__init__.py
names the beds)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from liggghts_inputs.physics.materials import InputError, Material

#: how a bed is held: side walls, periodic boundaries, or the quasi-2D gap between two walls
CONTAINERS = ("walls", "periodic", "gap")


@dataclass(frozen=True)
class Wall:
    """A plane wall of the container: LIGGGHTS fix ``name`` (wall/gran primitive ``axis``plane at
    ``position``), of atom type 3 (side walls) or 4 (bottom); ``inward`` is the sign of the normal
    pointing into the container along ``axis``."""

    name: str
    axis: str
    position: float
    inward: int
    atom_type: int

    def fix(self) -> str:
        return (
            f"fix            {self.name} all wall/gran ${{contact_model}} primitive type {self.atom_type} "
            f"{self.axis}plane {self.position!r}"
        )

    def overlap(self, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
        """The overlap of every sphere with this wall (negative: apart) [m]."""
        k = "xyz".index(self.axis)
        return radii - self.inward * (centres[:, k] - self.position)


class Container:
    """What every bed has: its materials, its container (walls, periodic sides, box) and how the
    box is cut into MPI sub-domains. A bed class gives ``material``, ``wall``, ``bottom``,
    ``container``, ``gap``, ``label``, ``planar``, ``columns`` and :meth:`box`."""

    def _check_container(self, where: str, min_gap: float = 1.0) -> None:
        """A known container; a gap (front-to-back wall distance, in diameters) only for `gap`, at
        least ``min_gap``, around a single row of particles."""
        if self.container not in CONTAINERS:
            raise InputError(f"{where}: container {self.container!r}: known are {', '.join(CONTAINERS)}")
        if self.container == "gap":
            if self.depth != 1:
                raise InputError(
                    f"{where}: a gap container (front and back walls) holds a single row of "
                    f"particles: depth must be 1, not {self.depth}"
                )
            if self.gap is None or not (math.isfinite(self.gap) and self.gap >= min_gap):
                raise InputError(
                    f"{where}: gap = {self.gap}: the front and back walls must stand at least "
                    f"{min_gap:g} particle diameters apart, the largest particle's diameter "
                    "(the experiment's: a little more than one, thesis 3.2.1)"
                )
        elif self.gap is not None:
            raise InputError(f"{where}: gap = {self.gap} given for a {self.container!r} container (only 'gap' has one)")

    def _label_tail(self) -> str:
        """The container and bottom part of a bed's name: [-periodic|-gap<g>][-on-<bottom>]."""
        tail = {"periodic": "-periodic", "gap": f"-gap{self.gap:g}" if self.gap is not None else ""}.get(
            self.container, ""
        )
        if self.bottom is not None and self.bottom.name != self.wall.name:
            tail += f"-on-{self.bottom.name}"
        return tail

    @property
    def bottom_material(self) -> Material:
        return self.bottom if self.bottom is not None else self.wall

    def atom_types(self, incident: Material) -> list[Material]:
        """Materials of the bed decks' atom types: 1 bed, 2 incident, 3 side walls, 4 bottom."""
        return [self.material, incident, self.wall, self.bottom_material]

    @property
    def d(self) -> float:
        return self.material.d

    @property
    def container_width(self) -> float:
        """Inside width W of the container along x [m] (planar: W = width * d, the odd layers fill it)."""
        xlo, xhi, _, _ = self.box()
        return xhi - xlo

    @property
    def container_depth(self) -> float:
        """Inside depth of the container along y [m] (a planar bed without walls in y: 2 d of box)."""
        _, _, ylo, yhi = self.box()
        return yhi - ylo

    def walls(self) -> list[Wall]:
        """The container's walls, in the order the decks define them (bottom, left, right, front, back)."""
        xlo, xhi, ylo, yhi = self.box()
        out = [Wall("bottom", "z", 0.0, +1, 4)]
        if self.container != "periodic":
            out += [Wall("left", "x", xlo, +1, 3), Wall("right", "x", xhi, -1, 3)]
        if self.container == "gap" or (self.container == "walls" and not self.planar):
            out += [Wall("front", "y", ylo, +1, 3), Wall("back", "y", yhi, -1, 3)]
        return out

    def boundary(self) -> tuple[str, str]:
        """LIGGGHTS's boundary flags in x and y: 'p' periodic, 'f' fixed."""
        if self.container == "periodic":
            return ("p", "f") if self.planar else ("p", "p")
        return ("f", "f")

    def margins(self, r: float) -> tuple[float, float]:
        """``r`` along x and along y where the container has walls there, 0 where it has none
        (periodic sides, or a planar bed's open y)."""
        axes = {w.axis for w in self.walls()}
        return (r if "x" in axes else 0.0), (r if "y" in axes else 0.0)

    def period(self) -> tuple[float | None, float | None]:
        """The periodic cell's lengths in x and y (None where the container is not periodic)."""
        xlo, xhi, ylo, yhi = self.box()
        bx, by = self.boundary()
        return (xhi - xlo if bx == "p" else None, yhi - ylo if by == "p" else None)

    def domain_variables(self) -> dict:
        """The bed decks' box: the container, a margin of one d beyond its walls, and the boundary
        flags."""
        xlo, xhi, ylo, yhi = self.box()
        bx, by = self.boundary()
        mx, my = self.margins(self.d)
        return {
            "bx": bx,
            "by": by,
            "xlo": repr(xlo - mx),
            "xhi": repr(xhi + mx),
            "ylo": repr(ylo - my),
            "yhi": repr(yhi + my),
        }

    def container_include(self) -> str:
        """The wall fixes, for in.bed_settle and in.bed_impact (one ``fix wall/gran`` per wall)."""
        lines = [f"# {self.label}: the container's walls (liggghts_inputs.beds)"]
        return "\n".join(lines + [w.fix() for w in self.walls()]) + "\n"

    def wall_history_dump(self, path_variable: str = "${out}/dump.walls") -> str:
        """The thesis law's wall contacts: each wall's per-particle history (delta_max [1], R_c [3])."""
        cols = " ".join(f"f_history_{w.name}[1] f_history_{w.name}[3]" for w in self.walls())
        n = 4 + 2 * len(self.walls())  # id x y z, then two per wall
        fmt = " ".join(["%d"] + ["%.17g"] * (n - 1))
        return (
            f"dump           walls bed custom 1 {path_variable} id x y z {cols}\n"
            f'dump_modify    walls sort id format "{fmt}"\n'
        )

    def processor_grid(self, ranks: int) -> tuple[int, int, int]:
        """LIGGGHTS's processor grid for ``ranks`` MPI ranks. A bed is flat next to its box, which is
        mostly empty above it, so it is never cut in z. A planar bed is cut along x only
        (ranks x 1 x 1); a deeper one into px x py columns, the factorisation whose sub-domains are
        closest to square in x-y. Each sub-domain keeps at least one column of particles."""
        if not (isinstance(ranks, int) and not isinstance(ranks, bool) and ranks >= 1):
            raise InputError(f"bed {self.label}: ranks = {ranks!r}: the number of MPI ranks must be an integer >= 1")
        nx, ny = self.columns
        if self.planar:
            if ranks > nx:
                raise InputError(
                    f"bed {self.label}: {ranks} MPI ranks: a planar bed {nx} particles wide "
                    f"can be cut into at most {nx} sub-domains along x"
                )
            return (ranks, 1, 1)
        options = [
            (px, ranks // px) for px in range(1, ranks + 1) if ranks % px == 0 and px <= nx and ranks // px <= ny
        ]
        if not options:
            raise InputError(
                f"bed {self.label}: {ranks} MPI ranks: a bed of {nx} x {ny} columns "
                f"cannot be cut into {ranks} sub-domains of at least one column each"
            )
        lx, ly = self.container_width, self.container_depth
        px, py = min(options, key=lambda o: (abs(math.log((lx / o[0]) / (ly / o[1]))), -o[0]))
        return (px, py, 1)
