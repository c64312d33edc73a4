"""Beds of particles: geometry, impact positions and the LIGGGHTS include that creates them.

The thesis's numerical beds (thesis 4.2, Fig 4.3) stand in a container of
perspex (bottom z = 0, side walls x = 0 and x = W):

- orthorhombic (2D hexagonal, Fig 4.3a): odd layers (1st = bottom, 3rd, ...) of
  ``width`` particles, even layers of ``width - 1`` sitting in the hollows;
- rectangular (Fig 4.3b): every layer of ``width`` particles straight above
  the one below.

The bottom may be of another material than the side walls (a compliant
bottom, thesis Fig 3.20). All
centres lie in the plane y = 0, and the bed stays strictly planar: every
contact normal and every wall normal lies in that plane and no velocity has a
y component, so every force, in floating point too, has a y component of
exactly 0 (the tests check it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .materials import InputError, Material

#: impact cases of thesis Fig 3.16 / 4.6: local impact angle alpha [deg]
CASE_ANGLE_DEG = {1: 90.0, 2: 60.0, 3: 75.0}
STACKINGS = ("orthorhombic", "rectangular")


@dataclass(frozen=True)
class Bed:
    """An orthorhombic bed.

    Parameters
    ----------
    material : Material   bed particles (needs d)
    wall : Material       container (bottom and side walls)
    layers : int          number of layers (>= 1)
    width : int           particles in an odd layer (even layers have width - 1 when orthorhombic)
    stacking : str        'orthorhombic' or 'rectangular'
    bottom : Material     the container's bottom (default: ``wall``)
    """

    material: Material
    wall: Material
    layers: int
    width: int = 42
    stacking: str = "orthorhombic"
    bottom: Material | None = None

    def __post_init__(self):
        where = f"bed {self.width}x1x{self.layers}"
        if self.stacking not in STACKINGS:
            raise InputError(f"{where}: stacking {self.stacking!r}: known are {', '.join(STACKINGS)}")
        if not (isinstance(self.layers, int) and self.layers >= 1):
            raise InputError(f"{where}: layers = {self.layers}: a bed needs at least one layer")
        if not (isinstance(self.width, int) and self.width >= 2):
            raise InputError(f"{where}: width = {self.width}: an odd layer needs at least 2 particles")
        self.material.radius  # a bed particle must have a diameter

    @property
    def bottom_material(self) -> Material:
        return self.bottom if self.bottom is not None else self.wall

    @property
    def label(self) -> str:
        """<material>-<width>x1x<layers>[-rect][-on-<bottom>], as in result paths."""
        lab = f"{self.material.name}-{self.width}x1x{self.layers}"
        if self.stacking == "rectangular":
            lab += "-rect"
        if self.bottom is not None and self.bottom.name != self.wall.name:
            lab += f"-on-{self.bottom.name}"
        return lab

    def atom_types(self, incident: Material) -> list[Material]:
        """Materials of the bed decks' atom types: 1 bed, 2 incident, 3 side walls, 4 bottom."""
        return [self.material, incident, self.wall, self.bottom_material]

    @property
    def rectangular(self) -> bool:
        return self.stacking == "rectangular"

    def layer_size(self, k: int) -> int:
        """Particles in layer k (0 = bottom)."""
        return self.width if (self.rectangular or k % 2 == 0) else self.width - 1

    @property
    def d(self) -> float:
        return self.material.d

    @property
    def container_width(self) -> float:
        """W = width * d: the odd layers fill the container exactly [m]."""
        return self.width * self.d

    @property
    def layer_spacing(self) -> float:
        """Vertical distance of layers: d sqrt(3)/2 (orthorhombic) or d (rectangular) [m]."""
        return self.d if self.rectangular else self.d * math.sqrt(3.0) / 2.0

    def positions(self) -> np.ndarray:
        """Centres (n, 3) [m], layer by layer from the bottom, left to right."""
        r = 0.5 * self.d
        rows = []
        for k in range(self.layers):
            n = self.layer_size(k)
            x0 = r if (self.rectangular or k % 2 == 0) else self.d
            x = x0 + self.d * np.arange(n)
            z = np.full(n, r + k * self.layer_spacing)
            rows.append(np.column_stack([x, np.zeros(n), z]))
        return np.vstack(rows)

    @property
    def n_particles(self) -> int:
        return sum(self.layer_size(k) for k in range(self.layers))

    def column_below_target(self) -> list[int]:
        """Atom ids (1-based, creation order) of the target and the particles straight below it
        (rectangular beds: the thesis's target, particle 2, ..., bottom-middle particle)."""
        p = self.positions()
        xt = self.target()[0]
        ids = [i + 1 for i in range(len(p)) if np.isclose(p[i, 0], xt)]
        return sorted(ids, key=lambda i: -p[i - 1, 2])

    def processor_grid(self, ranks: int) -> tuple[int, int, int]:
        """LIGGGHTS's processor grid for ``ranks`` MPI ranks: a planar bed is wide and one particle
        deep, and its box is mostly empty above it, so it is cut along x only (ranks x 1 x 1); each
        sub-domain keeps at least one column of particles."""
        if not (isinstance(ranks, int) and not isinstance(ranks, bool) and ranks >= 1):
            raise InputError(f"bed {self.label}: ranks = {ranks!r}: the number of MPI ranks must be an integer >= 1")
        if ranks > self.width:
            raise InputError(f"bed {self.label}: {ranks} MPI ranks: a planar bed {self.width} particles wide can be "
                             f"cut into at most {self.width} sub-domains along x")
        return (ranks, 1, 1)

    @property
    def top_z(self) -> float:
        """Centre height of the top layer [m]."""
        return 0.5 * self.d + (self.layers - 1) * self.layer_spacing

    def top_layer(self) -> np.ndarray:
        """Centres of the top layer."""
        p = self.positions()
        return p[np.isclose(p[:, 2], self.top_z)]

    def target(self) -> np.ndarray:
        """The top-layer particle nearest the middle (the left one of two equally near)."""
        top = self.top_layer()
        return top[np.argmin(np.abs(top[:, 0] - 0.5 * self.container_width) + 1e-12 * top[:, 0])]

    def impact_point(self, case: int, incident: Material) -> tuple[float, float]:
        """(x, z) of the incident centre at first touch for impact case 1, 2 or 3.

        Case 1: centre-on the target (alpha = 90 deg); case 2: into the hollow between the target
        and its right neighbour (alpha = 60 deg for equal spheres); case 3: offset 2R cos 75 deg
        from the target's centre (alpha = 75 deg), R the bed particle radius (thesis Fig 4.6).
        """
        if case not in CASE_ANGLE_DEG:
            raise InputError(f"bed {self.label}: impact case {case!r}: the thesis's cases are 1, 2 and 3")
        r, ri = 0.5 * self.d, incident.radius
        xt, _, zt = (float(c) for c in self.target())
        contact = r + ri
        if case == 1:
            dx = 0.0
        elif case == 2:
            dx = r
        else:
            dx = 2.0 * r * math.cos(math.radians(CASE_ANGLE_DEG[3]))
        top_x = self.top_layer()[:, 0]
        neighbour_ok = case != 2 or np.any(np.isclose(top_x, xt + self.d))
        if not (neighbour_ok and xt + dx - ri >= 0.0 and xt + dx + ri <= self.container_width):
            raise InputError(f"bed {self.label}: too narrow for impact case {case} (the incident particle "
                             "must come down over the top layer, inside the container)")
        dz = math.sqrt(contact ** 2 - dx ** 2)
        return xt + dx, zt + dz

    def create_atoms_include(self, atom_type: int = 1) -> str:
        """LIGGGHTS commands creating the bed's particles (one `create_atoms single` each)."""
        lines = [f"# {self.label}: {self.n_particles} particles of {self.material.name}, "
                 f"container width {self.container_width!r} m"]
        lines += [f"create_atoms {atom_type} single {float(x)!r} {float(y)!r} {float(z)!r} units box"
                  for x, y, z in self.positions()]
        return "\n".join(lines) + "\n"
