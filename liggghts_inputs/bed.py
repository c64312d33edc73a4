"""Beds of particles: geometry, container, impact positions and the LIGGGHTS includes that build them.

The thesis's numerical beds (thesis 4.2, Fig 4.3) stand in a container of
perspex (bottom z = 0, side walls x = 0 and x = W):

- orthorhombic (2D hexagonal, Fig 4.3a): odd layers (1st = bottom, 3rd, ...) of
  ``width`` particles, even layers of ``width - 1`` sitting in the hollows;
- rectangular (Fig 4.3b): every layer of ``width`` particles straight above
  the one below.

All centres of such a planar bed (``depth`` 1) lie in the plane y = 0, and the bed stays
strictly planar: every contact normal and every wall normal lies in that plane and no velocity
has a y component, so every force, in floating point too, has a y component of exactly 0 (the
tests check it).

Beds of any depth: ``width`` x ``depth`` x ``layers`` particles,

- close packed (hexagonal close packed, ABAB...): each layer a triangular lattice of ``depth``
  rows of ``width`` particles (rows d sqrt(3)/2 apart, every other row shifted by d/2), every
  other layer shifted into the hollows of the one below, layers d sqrt(2/3) apart;
- rectangular (simple cubic): every particle straight above, behind and beside its neighbours.

The container (:attr:`Bed.container`): ``walls`` (side walls at the lattice's extent; a planar
bed has none in y), ``periodic`` (periodic in x, and in y for a bed deeper than one particle: an
unbounded layer), or ``gap`` (a planar bed between front and back walls ``gap`` diameters apart,
the quasi-2D container of the experiment, thesis 3.2.1: its particles are free to leave the
plane). The bottom may be of another material than the side walls (a compliant bottom, thesis
Fig 3.20).

Names, as in result paths (:attr:`Bed.label`):
``<material>-<width>x<depth>x<layers>[-rect][-periodic | -gap<g>][-on-<bottom>]``, e.g.
``nylon-42x1x9``, ``steel_100Cr6-5x1x3-rect``, ``nylon-12x12x6``, ``nylon-16x16x6-periodic``,
``nylon-42x1x9-gap1.1``, ``nylon-42x1x9-on-bottom_E1e6``.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from .materials import InputError, Material

#: impact cases of thesis Fig 3.16 / 4.6: local impact angle alpha [deg]
CASE_ANGLE_DEG = {1: 90.0, 2: 60.0, 3: 75.0}
STACKINGS = ("orthorhombic", "rectangular")
CONTAINERS = ("walls", "periodic", "gap")
#: a bed's name (:attr:`Bed.label`): material, width x depth x layers, stacking, container, bottom
LABEL = re.compile(r"^([A-Za-z][A-Za-z0-9_]*)-([0-9]+)x([0-9]+)x([0-9]+)(-rect)?"
                   r"(-periodic|-gap[0-9]+(?:\.[0-9]+)?)?(?:-on-([A-Za-z][A-Za-z0-9_]*))?$")
#: the same as a Snakemake wildcard constraint
LABEL_WILDCARD = LABEL.pattern[1:-1]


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
        return (f"fix            {self.name} all wall/gran ${{contact_model}} primitive type {self.atom_type} "
                f"{self.axis}plane {self.position!r}")

    def overlap(self, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
        """The overlap of every sphere with this wall (negative: apart) [m]."""
        k = "xyz".index(self.axis)
        return radii - self.inward * (centres[:, k] - self.position)


@dataclass(frozen=True)
class Bed:
    """A lattice bed in its container.

    Parameters
    ----------
    material : Material   bed particles (needs d)
    wall : Material       container (bottom and side walls)
    layers : int          number of layers (>= 1)
    width : int           particles along x (a planar orthorhombic bed: in an odd layer; even layers
                          have width - 1 inside side walls)
    stacking : str        'orthorhombic' (close packed) or 'rectangular'
    bottom : Material     the container's bottom (default: ``wall``)
    depth : int           particle rows along y (1: a planar bed)
    container : str       'walls', 'periodic' or 'gap' (see the module docstring)
    gap : float           'gap' only: front-to-back wall distance in particle diameters (>= 1)
    """

    material: Material
    wall: Material
    layers: int
    width: int = 42
    stacking: str = "orthorhombic"
    bottom: Material | None = None
    depth: int = 1
    container: str = "walls"
    gap: float | None = None

    def __post_init__(self):
        where = f"bed {self.material.name}-{self.width}x{self.depth}x{self.layers}"
        if self.stacking not in STACKINGS:
            raise InputError(f"{where}: stacking {self.stacking!r}: known are {', '.join(STACKINGS)}")
        if self.container not in CONTAINERS:
            raise InputError(f"{where}: container {self.container!r}: known are {', '.join(CONTAINERS)}")
        if not (isinstance(self.layers, int) and self.layers >= 1):
            raise InputError(f"{where}: layers = {self.layers}: a bed needs at least one layer")
        if not (isinstance(self.width, int) and self.width >= 2):
            raise InputError(f"{where}: width = {self.width}: a layer needs at least 2 particles along x")
        if not (isinstance(self.depth, int) and self.depth >= 1):
            raise InputError(f"{where}: depth = {self.depth}: a bed needs at least one row of particles")
        if self.container == "gap":
            if self.depth != 1:
                raise InputError(f"{where}: a gap container (front and back walls) holds a planar bed: "
                                 f"depth must be 1, not {self.depth}")
            if self.gap is None or not (math.isfinite(self.gap) and self.gap >= 1.0):
                raise InputError(f"{where}: gap = {self.gap}: the front and back walls must stand at least one "
                                 "particle diameter apart (the experiment's: a little more than one, thesis 3.2.1)")
        elif self.gap is not None:
            raise InputError(f"{where}: gap = {self.gap} given for a {self.container!r} container (only 'gap' has one)")
        if (self.container == "periodic" and self.depth > 1 and self.stacking == "orthorhombic"
                and self.depth % 2):
            raise InputError(f"{where}: a periodic close-packed bed needs an even depth (its rows alternate), "
                             f"not {self.depth}")
        self.material.radius  # a bed particle must have a diameter

    # --- names and materials -------------------------------------------------------------
    @property
    def planar(self) -> bool:
        return self.depth == 1

    @property
    def bottom_material(self) -> Material:
        return self.bottom if self.bottom is not None else self.wall

    @property
    def label(self) -> str:
        """<material>-<width>x<depth>x<layers>[-rect][-periodic|-gap<g>][-on-<bottom>], as in result paths."""
        lab = f"{self.material.name}-{self.width}x{self.depth}x{self.layers}"
        if self.stacking == "rectangular":
            lab += "-rect"
        if self.container == "periodic":
            lab += "-periodic"
        elif self.container == "gap":
            lab += f"-gap{self.gap:g}"
        if self.bottom is not None and self.bottom.name != self.wall.name:
            lab += f"-on-{self.bottom.name}"
        return lab

    def atom_types(self, incident: Material) -> list[Material]:
        """Materials of the bed decks' atom types: 1 bed, 2 incident, 3 side walls, 4 bottom."""
        return [self.material, incident, self.wall, self.bottom_material]

    @property
    def rectangular(self) -> bool:
        return self.stacking == "rectangular"

    @property
    def d(self) -> float:
        return self.material.d

    # --- the lattice ---------------------------------------------------------------------
    @property
    def _walled_x(self) -> bool:
        return self.container != "periodic"

    def layer_size(self, k: int) -> int:
        """Particles in layer k (0 = bottom)."""
        if self.planar:
            short = not self.rectangular and k % 2 == 1 and self._walled_x
            return self.width - 1 if short else self.width
        return self.width * self.depth

    @property
    def row_spacing(self) -> float:
        """Distance of the rows of a layer along y: d sqrt(3)/2 (close packed) or d [m]."""
        return self.d if self.rectangular else self.d * math.sqrt(3.0) / 2.0

    @property
    def layer_spacing(self) -> float:
        """Vertical distance of layers: planar d sqrt(3)/2, close packed d sqrt(2/3), rectangular d [m]."""
        if self.rectangular:
            return self.d
        return self.d * math.sqrt(3.0) / 2.0 if self.planar else self.d * math.sqrt(2.0 / 3.0)

    def positions(self) -> np.ndarray:
        """Centres (n, 3) [m], layer by layer from the bottom, row by row, left to right."""
        r, d = 0.5 * self.d, self.d
        rows = []
        for k in range(self.layers):
            z = r + k * self.layer_spacing
            if self.planar:
                n = self.layer_size(k)
                x0 = r if (self.rectangular or k % 2 == 0) else d
                x = self._wrap(x0 + d * np.arange(n))
                rows.append(np.column_stack([x, np.zeros(n), np.full(n, z)]))
                continue
            for j in range(self.depth):
                if self.rectangular:
                    x0, y = r, r + j * d
                else:  # hexagonal close packed: B layers sit over the A layer's hollows
                    b = k % 2
                    x0 = r + 0.5 * d * ((j + b) % 2)
                    y = r + j * self.row_spacing + b * d * math.sqrt(3.0) / 6.0
                x = self._wrap(x0 + d * np.arange(self.width))
                rows.append(np.column_stack([x, np.full(self.width, y), np.full(self.width, z)]))
        return np.vstack(rows)

    def _wrap(self, x: np.ndarray) -> np.ndarray:
        """x into the periodic cell [0, width d) (a periodic bed's shifted rows wrap around)."""
        return np.mod(x, self.width * self.d) if self.container == "periodic" else x

    @property
    def n_particles(self) -> int:
        return sum(self.layer_size(k) for k in range(self.layers))

    # --- the container -------------------------------------------------------------------
    def box(self) -> tuple[float, float, float, float]:
        """(xlo, xhi, ylo, yhi) of the container's inside [m]: the side walls (touching the outermost
        particles), or the periodic cell."""
        d = self.d
        if self.container == "periodic":
            ylen = self.depth * self.row_spacing if not self.planar else d
            ylo = 0.0 if not self.planar else -0.5 * d
            return 0.0, self.width * d, ylo, ylo + ylen
        p = self.positions()
        r = 0.5 * d
        xhi = self.width * d if self.planar else float(p[:, 0].max() + r)
        if self.container == "gap":
            return 0.0, xhi, -0.5 * self.gap * d, 0.5 * self.gap * d
        if self.planar:
            return 0.0, xhi, -d, d   # no wall in y: the planar bed keeps itself in y = 0
        return 0.0, xhi, 0.0, float(p[:, 1].max() + r)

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

    def domain_variables(self) -> dict:
        """The bed decks' box: its extent in x and y (a margin of one d beyond fixed walls) and the
        boundary flags."""
        xlo, xhi, ylo, yhi = self.box()
        bx, by = self.boundary()
        d = self.d
        mx, my = (0.0 if bx == "p" else d), (0.0 if by == "p" else d)
        if self.planar and by == "f" and self.container != "gap":
            ylo, yhi, my = -d, d, 0.0
        return {"bx": bx, "by": by, "xlo": repr(xlo - mx), "xhi": repr(xhi + mx),
                "ylo": repr(ylo - my), "yhi": repr(yhi + my)}

    def container_include(self) -> str:
        """The wall fixes, for in.bed_settle and in.bed_impact (one ``fix wall/gran`` per wall)."""
        lines = [f"# {self.label}: the container's walls (liggghts_inputs.bed)"]
        return "\n".join(lines + [w.fix() for w in self.walls()]) + "\n"

    def wall_history_dump(self, path_variable: str = "${out}/dump.walls") -> str:
        """The thesis law's wall contacts: each wall's per-particle history (delta_max [1], R_c [3])."""
        cols = " ".join(f"f_history_{w.name}[1] f_history_{w.name}[3]" for w in self.walls())
        n = 4 + 2 * len(self.walls())  # id x y z, then two per wall
        fmt = " ".join(["%d"] + ["%.17g"] * (n - 1))
        return (f"dump           walls bed custom 1 {path_variable} id x y z {cols}\n"
                f"dump_modify    walls sort id format \"{fmt}\"\n")

    # --- targets and impact points ------------------------------------------------------
    def column_below_target(self) -> list[int]:
        """Atom ids (1-based, creation order) of the target and the particles straight below it
        (rectangular beds: the thesis's target, particle 2, ..., bottom-middle particle)."""
        p = self.positions()
        xt, yt = self.target()[:2]
        ids = [i + 1 for i in range(len(p)) if np.isclose(p[i, 0], xt) and np.isclose(p[i, 1], yt)]
        return sorted(ids, key=lambda i: -p[i - 1, 2])

    def processor_grid(self, ranks: int) -> tuple[int, int, int]:
        """LIGGGHTS's processor grid for ``ranks`` MPI ranks. A bed is flat next to its box, which is
        mostly empty above it, so it is never cut in z. A planar bed is cut along x only
        (ranks x 1 x 1); a deeper one into px x py columns, the factorisation whose sub-domains are
        closest to square in x-y. Each sub-domain keeps at least one column of particles."""
        if not (isinstance(ranks, int) and not isinstance(ranks, bool) and ranks >= 1):
            raise InputError(f"bed {self.label}: ranks = {ranks!r}: the number of MPI ranks must be an integer >= 1")
        if self.planar:
            if ranks > self.width:
                raise InputError(f"bed {self.label}: {ranks} MPI ranks: a planar bed {self.width} particles wide "
                                 f"can be cut into at most {self.width} sub-domains along x")
            return (ranks, 1, 1)
        options = [(px, ranks // px) for px in range(1, ranks + 1)
                   if ranks % px == 0 and px <= self.width and ranks // px <= self.depth]
        if not options:
            raise InputError(f"bed {self.label}: {ranks} MPI ranks: a bed of {self.width} x {self.depth} columns "
                             f"cannot be cut into {ranks} sub-domains of at least one column each")
        lx, ly = self.container_width, self.container_depth
        px, py = min(options, key=lambda o: (abs(math.log((lx / o[0]) / (ly / o[1]))), -o[0]))
        return (px, py, 1)

    @property
    def top_z(self) -> float:
        """Centre height of the top layer [m]."""
        return 0.5 * self.d + (self.layers - 1) * self.layer_spacing

    def top_layer(self) -> np.ndarray:
        """Centres of the top layer."""
        p = self.positions()
        return p[np.isclose(p[:, 2], self.top_z)]

    def target(self) -> np.ndarray:
        """The top-layer particle nearest the middle of the container (the left, then front, one of
        equally near ones)."""
        top = self.top_layer()
        xlo, xhi, ylo, yhi = self.box()
        xm = 0.5 * (xlo + xhi)
        ym = 0.0 if self.planar else 0.5 * (ylo + yhi)
        dist = np.abs(top[:, 0] - xm) + np.abs(top[:, 1] - ym)
        return top[np.argmin(dist + 1e-12 * (top[:, 0] + 1e-3 * top[:, 1]))]

    def impact_point(self, case: int, incident: Material) -> tuple[float, float, float]:
        """(x, y, z) of the incident centre at first touch for impact case 1, 2 or 3.

        Case 1: centre-on the target (alpha = 90 deg); case 2: into the hollow between the target
        and its right neighbour along x (alpha = 60 deg for equal spheres); case 3: offset 2R cos 75 deg
        along x from the target's centre (alpha = 75 deg), R the bed particle radius (thesis Fig 4.6).
        """
        if case not in CASE_ANGLE_DEG:
            raise InputError(f"bed {self.label}: impact case {case!r}: the thesis's cases are 1, 2 and 3")
        r, ri = 0.5 * self.d, incident.radius
        xt, yt, zt = (float(c) for c in self.target())
        contact = r + ri
        if case == 1:
            dx = 0.0
        elif case == 2:
            dx = r
        else:
            dx = 2.0 * r * math.cos(math.radians(CASE_ANGLE_DEG[3]))
        top = self.top_layer()
        row = top[np.isclose(top[:, 1], yt)]
        neighbour_ok = case != 2 or np.any(np.isclose(row[:, 0], xt + self.d))
        xlo, xhi, ylo, yhi = self.box()
        inside_x = self.container == "periodic" or (xt + dx - ri >= xlo and xt + dx + ri <= xhi)
        inside_y = self.planar and self.container != "gap" or (yt - ri >= ylo and yt + ri <= yhi)
        if not (neighbour_ok and inside_x and inside_y):
            raise InputError(f"bed {self.label}: too narrow for impact case {case} (the incident particle "
                             "must come down over the top layer, inside the container)")
        dz = math.sqrt(contact ** 2 - dx ** 2)
        return xt + dx, yt, zt + dz

    def create_atoms_include(self, atom_type: int = 1) -> str:
        """LIGGGHTS commands creating the bed's particles (one `create_atoms single` each)."""
        lines = [f"# {self.label}: {self.n_particles} particles of {self.material.name}, "
                 f"container {self.container_width!r} m x {self.container_depth!r} m"]
        lines += [f"create_atoms {atom_type} single {float(x)!r} {float(y)!r} {float(z)!r} units box"
                  for x, y, z in self.positions()]
        return "\n".join(lines) + "\n"
