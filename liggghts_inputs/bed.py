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

Beds poured at random (:class:`PouredBed`): LIGGGHTS's own insertion with a seed and a normal
size distribution (mean and standard deviation), then settled.

Names, as in result paths (:attr:`Bed.label`, :attr:`PouredBed.label`):
``<material>-<width>x<depth>x<layers>[-rect][-sd<s>][-jitter<j>][-seed<k>][-periodic | -gap<g>][-on-<bottom>]``
(an imperfect lattice: diameters and positions scattered, :class:`Bed`) or
``<material>-poured<particles>-<width>x<depth>[-sd<s>][-seed<k>][-periodic | -gap<g>][-on-<bottom>]``,
e.g. ``nylon-42x1x9``, ``steel_100Cr6-5x1x3-rect``, ``nylon-12x12x6``, ``nylon-16x16x6-periodic``,
``nylon-42x1x9-gap1.1``, ``nylon-42x1x9-on-bottom_E1e6``, ``nylon-poured200-8x8-sd0.1-seed3``.
"""
from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass

import numpy as np

from .materials import InputError, Material

#: impact cases of thesis Fig 3.16 / 4.6: local impact angle alpha [deg]
CASE_ANGLE_DEG = {1: 90.0, 2: 60.0, 3: 75.0}
STACKINGS = ("orthorhombic", "rectangular")
CONTAINERS = ("walls", "periodic", "gap")
#: a bed's name (:attr:`Bed.label`, :attr:`PouredBed.label`): material, then a lattice
#: (width x depth x layers, stacking) or a pour (particles, container width x depth in mean
#: diameters, size spread, seed), then the container and the bottom
LABEL = re.compile(
    r"^(?P<material>[A-Za-z][A-Za-z0-9_]*)-"
    r"(?:(?P<width>[0-9]+)x(?P<depth>[0-9]+)x(?P<layers>[0-9]+)(?P<rect>-rect)?"
    r"(?:-sd(?P<lsd>[0-9]+(?:\.[0-9]+)?))?(?:-jitter(?P<jitter>[0-9]+(?:\.[0-9]+)?))?(?:-seed(?P<lseed>[0-9]+))?"
    r"|poured(?P<particles>[0-9]+)-(?P<pwidth>[0-9]+)x(?P<pdepth>[0-9]+)"
    r"(?:-sd(?P<sd>[0-9]+(?:\.[0-9]+)?))?(?:-seed(?P<seed>[0-9]+))?)"
    r"(?P<container>-periodic|-gap(?P<gap>[0-9]+(?:\.[0-9]+)?))?(?:-on-(?P<bottom>[A-Za-z][A-Za-z0-9_]*))?$")
#: the same as a Snakemake wildcard constraint (no groups of its own)
LABEL_WILDCARD = re.sub(r"\(\?P<\w+>", "(?:", LABEL.pattern[1:-1])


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
                raise InputError(f"{where}: a gap container (front and back walls) holds a single row of "
                                 f"particles: depth must be 1, not {self.depth}")
            if self.gap is None or not (math.isfinite(self.gap) and self.gap >= min_gap):
                raise InputError(f"{where}: gap = {self.gap}: the front and back walls must stand at least "
                                 f"{min_gap:g} particle diameters apart, the largest particle's diameter "
                                 "(the experiment's: a little more than one, thesis 3.2.1)")
        elif self.gap is not None:
            raise InputError(f"{where}: gap = {self.gap} given for a {self.container!r} container (only 'gap' has one)")

    def _label_tail(self) -> str:
        """The container and bottom part of a bed's name: [-periodic|-gap<g>][-on-<bottom>]."""
        tail = {"periodic": "-periodic", "gap": f"-gap{self.gap:g}" if self.gap is not None else ""}.get(
            self.container, "")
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
                raise InputError(f"bed {self.label}: {ranks} MPI ranks: a planar bed {nx} particles wide "
                                 f"can be cut into at most {nx} sub-domains along x")
            return (ranks, 1, 1)
        options = [(px, ranks // px) for px in range(1, ranks + 1)
                   if ranks % px == 0 and px <= nx and ranks // px <= ny]
        if not options:
            raise InputError(f"bed {self.label}: {ranks} MPI ranks: a bed of {nx} x {ny} columns "
                             f"cannot be cut into {ranks} sub-domains of at least one column each")
        lx, ly = self.container_width, self.container_depth
        px, py = min(options, key=lambda o: (abs(math.log((lx / o[0]) / (ly / o[1]))), -o[0]))
        return (px, py, 1)



@dataclass(frozen=True)
class Bed(Container):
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
    size_sd : float       an imperfect lattice: the diameters' relative standard deviation (normal,
                          cut at 2.5 sd; 0: every particle d)
    jitter : float        an imperfect lattice in the gap container: each centre's largest distance
                          from the mid-plane, in d (uniform; at most to the front and back walls)
    seed : int            the imperfections' random draw (numpy's default generator)

    An imperfect lattice (planar, orthorhombic) is built row by row from the bottom, in a container
    as wide as the widest full row (at least ``width`` d): the bottom row from the left wall, each
    sphere of its drawn diameter touching its left neighbour; every row above in the hollows of the
    row below (a full row's ends at the walls), moved sideways only as far as its neighbours need,
    at the lowest height that overlaps nothing; 1e-6 d of clearance everywhere. settling under gravity closes the
    clearances, and the positions then scatter as the sizes make them. Its impacts aim at the
    settled target particle (:meth:`case_offset`), their height from the settled surface.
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
    size_sd: float = 0.0
    jitter: float = 0.0
    seed: int = 1

    def __post_init__(self):
        where = f"bed {self.material.name}-{self.width}x{self.depth}x{self.layers}"
        if self.stacking not in STACKINGS:
            raise InputError(f"{where}: stacking {self.stacking!r}: known are {', '.join(STACKINGS)}")
        if not (isinstance(self.layers, int) and self.layers >= 1):
            raise InputError(f"{where}: layers = {self.layers}: a bed needs at least one layer")
        if not (isinstance(self.width, int) and self.width >= 2):
            raise InputError(f"{where}: width = {self.width}: a layer needs at least 2 particles along x")
        if not (isinstance(self.depth, int) and self.depth >= 1):
            raise InputError(f"{where}: depth = {self.depth}: a bed needs at least one row of particles")
        for name, top in (("size_sd", 0.1), ("jitter", 1.0)):
            val = getattr(self, name)
            if not (isinstance(val, (int, float)) and math.isfinite(val) and 0.0 <= val <= top):
                raise InputError(f"{where}: {name} = {val}: an imperfect lattice's tolerance must lie in "
                                 f"[0, {top:g}] (a fraction of the diameter; a larger size scatter is a "
                                 "different bed, not a lattice)")
        if not (isinstance(self.seed, int) and self.seed >= 0):
            raise InputError(f"{where}: seed = {self.seed}: a seed is an integer >= 0")
        if self.imperfect and (self.container == "periodic" or self.depth != 1 or self.stacking != "orthorhombic"):
            raise InputError(f"{where}: an imperfect lattice is a planar orthorhombic bed between walls (or in "
                             "the gap container)")
        if self.jitter and self.container != "gap":
            raise InputError(f"{where}: jitter = {self.jitter}: out-of-plane positions need the gap container "
                             "(front and back walls)")
        self._check_container(where, min_gap=float(self.diameters().max()) / self.d if self.imperfect else 1.0)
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
    def label(self) -> str:
        """<material>-<width>x<depth>x<layers>[-rect][-sd<s>][-jitter<j>][-seed<k>][-periodic|-gap<g>]
        [-on-<bottom>], as in result paths."""
        lab = f"{self.material.name}-{self.width}x{self.depth}x{self.layers}"
        lab += "-rect" if self.stacking == "rectangular" else ""
        if self.size_sd:
            lab += f"-sd{self.size_sd:g}"
        if self.jitter:
            lab += f"-jitter{self.jitter:g}"
        if self.imperfect and self.seed != 1:
            lab += f"-seed{self.seed}"
        return lab + self._label_tail()

    # --- an imperfect lattice ------------------------------------------------------------
    @property
    def imperfect(self) -> bool:
        return bool(self.size_sd or self.jitter)

    @property
    def from_surface(self) -> bool:
        """Whether impacts take their height from the settled surface (an imperfect lattice)."""
        return self.imperfect

    @functools.cached_property
    def _draw(self) -> tuple[np.ndarray, np.ndarray]:
        """(diameters (n,), distances from the mid-plane y (n,)) of an imperfect lattice, from ``seed``."""
        n = self._n_sites
        rng = np.random.default_rng(self.seed)
        diam = self.d * (1.0 + self.size_sd * np.clip(rng.standard_normal(n), -2.5, 2.5))
        y = np.zeros(n)
        if self.container == "gap":
            y = rng.uniform(-1.0, 1.0, n) * np.minimum(0.5 * self.jitter * self.d, 0.5 * (self.gap * self.d - diam))
        return diam, y

    def diameters(self) -> np.ndarray:
        """Every particle's diameter [m], in creation order."""
        return self._draw[0].copy() if self.imperfect else np.full(self.n_particles, self.d)

    @functools.cached_property
    def _imperfect(self) -> tuple[np.ndarray, float]:
        """(centres (n, 3), container width) of the imperfect lattice, built row by row (class doc)."""
        diam, ys = self._draw
        eps = 1.0e-6 * self.d
        rows, k0 = [], 0
        for k in range(self.layers):
            n = self.layer_size(k)
            rows.append(np.arange(k0, k0 + n))
            k0 += n
        full = [r for k, r in enumerate(rows) if k % 2 == 0]
        width = max(self.width * self.d, max(float(diam[r].sum()) for r in full) + (self.width + 1) * eps)
        p = np.zeros((self._n_sites, 3))
        p[:, 1] = ys
        for k, row in enumerate(rows):
            below = rows[k - 1] if k else None
            r = 0.5 * diam[row]
            gaps = 0.5 * (diam[row][:-1] + diam[row][1:]) + eps  # least distances of neighbours in the row
            if k == 0:    # the bottom row: from the left wall, each touching its left neighbour
                x = r[0] + eps + np.concatenate([[0.0], np.cumsum(gaps)])
            else:         # in the hollows of the row below (a full row: its ends at the walls)
                hollows = 0.5 * (p[below[:-1], 0] + p[below[1:], 0])
                x = hollows if k % 2 else np.concatenate([[r[0] + eps], hollows, [width - r[-1] - eps]])
                for j in range(1, len(row)):              # no overlap with the left neighbour ...
                    x[j] = max(x[j], x[j - 1] + gaps[j - 1])
                x[-1] = min(x[-1], width - r[-1] - eps)   # ... nor with the right wall
                for j in range(len(row) - 2, -1, -1):
                    x[j] = min(x[j], x[j + 1] - gaps[j])
            p[row, 0] = x
            z = 0.5 * diam[row] + eps
            if below is not None:  # the lowest height that overlaps no sphere of the row below
                dx = p[row, 0][:, None] - p[below, 0][None, :]
                dy = ys[row][:, None] - p[below, 1][None, :]
                h2 = (0.5 * (diam[below][None, :] + diam[row][:, None]) + eps) ** 2 - dx ** 2 - dy ** 2
                z = np.maximum(z, np.max(np.where(h2 > 0, p[below, 2][None, :] + np.sqrt(np.clip(h2, 0, None)), 0.0),
                                         axis=1))
            p[row, 2] = z
        return p, width

    @property
    def columns(self) -> tuple[int, int]:
        """Particle columns along x and y (what MPI sub-domains are counted in)."""
        return self.width, self.depth

    @property
    def rectangular(self) -> bool:
        return self.stacking == "rectangular"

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
        """Centres (n, 3) [m], layer by layer from the bottom, row by row, left to right (an
        imperfect lattice's as its sizes place them)."""
        return self._imperfect[0].copy() if self.imperfect else self._sites.copy()

    @functools.cached_property
    def _n_sites(self) -> int:
        return sum(self.layer_size(k) for k in range(self.layers))

    @functools.cached_property
    def _sites(self) -> np.ndarray:
        """The ideal lattice's sites (targets and impact points start from them), computed once."""
        return self._ideal_lattice()

    def _ideal_lattice(self) -> np.ndarray:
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
        return self._n_sites

    # --- the container -------------------------------------------------------------------
    def box(self) -> tuple[float, float, float, float]:
        """(xlo, xhi, ylo, yhi) of the container's inside [m]: the side walls (touching the outermost
        particles), or the periodic cell; a planar bed without walls in y has 2 d of box about y = 0."""
        d = self.d
        if self.container == "periodic":
            return (0.0, self.width * d) + ((-d, d) if self.planar else (0.0, self.depth * self.row_spacing))
        p = self._sites
        r = 0.5 * d
        xhi = self.width * d if self.planar else float(p[:, 0].max() + r)
        if self.imperfect:
            xhi = self._imperfect[1]
        if self.container == "gap":
            return 0.0, xhi, -0.5 * self.gap * d, 0.5 * self.gap * d
        if self.planar:
            return 0.0, xhi, -d, d   # no wall in y: the planar bed keeps itself in y = 0
        return 0.0, xhi, 0.0, float(p[:, 1].max() + r)

    # --- targets and impact points ------------------------------------------------------
    def column_below_target(self) -> list[int]:
        """Atom ids (1-based, creation order) of the target and the particles straight below it
        (rectangular beds: the thesis's target, particle 2, ..., bottom-middle particle)."""
        p = self._sites
        xt, yt = self.target()[:2]
        ids = [i + 1 for i in range(len(p)) if np.isclose(p[i, 0], xt) and np.isclose(p[i, 1], yt)]
        return sorted(ids, key=lambda i: -p[i - 1, 2])

    @property
    def top_z(self) -> float:
        """Centre height of the top layer's sites [m]."""
        return 0.5 * self.d + (self.layers - 1) * self.layer_spacing

    def top_layer(self) -> np.ndarray:
        """The top layer's sites."""
        p = self._sites
        return p[np.isclose(p[:, 2], self.top_z)]

    def target_id(self) -> int:
        """Atom id (1-based, creation order) of the target particle."""
        xt, yt, zt = self.target()
        p = self._sites
        return int(np.flatnonzero(np.isclose(p[:, 0], xt) & np.isclose(p[:, 1], yt) & np.isclose(p[:, 2], zt))[0]) + 1

    def target(self) -> np.ndarray:
        """The top-layer particle nearest the middle of the container (the left, then front, one of
        equally near ones)."""
        return self._target.copy()

    @functools.cached_property
    def _target(self) -> np.ndarray:
        top = self.top_layer()
        xlo, xhi, ylo, yhi = self.box()
        if self.imperfect:  # the ideal lattice's target (its container is a little wider)
            xhi = self.width * self.d
        dist = np.abs(top[:, 0] - 0.5 * (xlo + xhi)) + np.abs(top[:, 1] - 0.5 * (ylo + yhi))
        return top[np.argmin(dist + 1e-12 * (top[:, 0] + 1e-3 * top[:, 1]))]

    def impact_point(self, case: int, incident: Material) -> tuple[float, float, float]:
        """(x, y, z) of the incident centre at first touch for impact case 1, 2 or 3 (:meth:`_impact_point`,
        remembered per case and incident radius: the workflow asks for it many times)."""
        memo = self.__dict__.setdefault("_impact_points", {})
        key = (case, incident.radius)
        if key not in memo:
            memo[key] = self._impact_point(case, incident)
        return memo[key]

    def _impact_point(self, case: int, incident: Material) -> tuple[float, float, float]:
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
        dx = self.case_offset(case)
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

    def case_offset(self, case: int) -> float:
        """The impact point's offset along x from the target's centre for case 1, 2 or 3 [m]."""
        r = 0.5 * self.d
        return {1: 0.0, 2: r, 3: 2.0 * r * math.cos(math.radians(CASE_ANGLE_DEG[3]))}[case]

    def create_atoms_include(self, atom_type: int = 1) -> str:
        """LIGGGHTS commands creating the bed's particles (one `create_atoms single` each; an
        imperfect lattice's diameters one `set atom` each: the bed's atoms are created first, ids 1..n)."""
        lines = [f"# {self.label}: {self.n_particles} particles of {self.material.name}, "
                 f"container {self.container_width!r} m x {self.container_depth!r} m"]
        lines += [f"create_atoms {atom_type} single {float(x)!r} {float(y)!r} {float(z)!r} units box"
                  for x, y, z in self.positions()]
        lines.append(f"set type {atom_type} diameter {self.d!r} density {self.material.rho!r}")
        if self.imperfect:
            lines += [f"set atom {i + 1} diameter {float(di)!r} density {self.material.rho!r}"
                      for i, di in enumerate(self.diameters())]
        return "\n".join(lines) + "\n"


def _prime_at_least(n: int) -> int:
    """The smallest prime >= n (LIGGGHTS wants its random seeds prime and > 10000)."""
    def prime(k):
        return k > 1 and all(k % q for q in range(2, int(math.isqrt(k)) + 1))
    while not prime(n):
        n += 1
    return n


def normal_classes(mean: float, sd: float, k: int) -> list[float]:
    """k diameters standing for a normal size distribution N(mean, sd) truncated at +-2.5 sd: the
    number-weighted mean diameter of each of k classes of equal probability (equal number
    fractions 1/k), so that the classes' mean is the distribution's mean and their spread its
    standard deviation less the truncation (sd = 0: one class)."""
    return list(_normal_classes(float(mean), float(sd), int(k)))


@functools.lru_cache(maxsize=None)
def _normal_classes(mean: float, sd: float, k: int) -> tuple[float, ...]:
    if sd == 0.0:
        return (mean,)
    from math import erf, exp, sqrt, pi
    lo, hi = -2.5, 2.5
    cdf = lambda x: 0.5 * (1.0 + erf(x / sqrt(2.0)))  # noqa: E731
    pdf = lambda x: exp(-0.5 * x * x) / sqrt(2.0 * pi)  # noqa: E731
    p_lo, p_hi = cdf(lo), cdf(hi)
    edges = [lo]
    for i in range(1, k):  # class edges at equal probability steps (bisection of the cdf)
        target = p_lo + (p_hi - p_lo) * i / k
        a, b = lo, hi
        for _ in range(80):
            m = 0.5 * (a + b)
            a, b = (m, b) if cdf(m) < target else (a, m)
        edges.append(0.5 * (a + b))
    edges.append(hi)
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        z_mean = (pdf(a) - pdf(b)) / (cdf(b) - cdf(a))  # mean of the standard normal on [a, b]
        out.append(mean + sd * z_mean)
    return tuple(out)


@dataclass(frozen=True)
class PouredBed(Container):
    """A bed poured at random by LIGGGHTS's own insertion (``fix insert/pack``) and settled.

    ``particles`` spheres of ``material`` (its d is the mean diameter), their diameters normally
    distributed with relative standard deviation ``size_sd`` (as the thesis's sieved powders,
    §3.1.2), represented by ``classes`` diameters of equal number fractions
    (:func:`normal_classes`); inserted at random without overlap (``seed``) into the container,
    ``width`` x ``depth`` mean diameters wide, at a solid fraction ``insert_fraction``, up to a
    height that holds them all. The pour runs with LIGGGHTS's stock elastic hertz law and a drag
    (no contact can yield while the particles fall and collide); at rest the bed's contacts go to the
    contact law of the settling, each on its virgin curve (see ``in.bed_settle``).

    Name: ``<material>-poured<particles>-<width>x<depth>[-sd<s>][-seed<k>][-periodic|-gap<g>][-on-<bottom>]``.
    """

    material: Material
    wall: Material
    particles: int
    width: int
    depth: int
    size_sd: float = 0.0
    seed: int = 1
    bottom: Material | None = None
    container: str = "walls"
    gap: float | None = None
    classes: int = 7
    insert_fraction: float = 0.3

    def __post_init__(self):
        where = f"bed {self.material.name}-poured{self.particles}-{self.width}x{self.depth}"
        if not (isinstance(self.particles, int) and self.particles >= 1):
            raise InputError(f"{where}: particles = {self.particles}: a poured bed needs at least one particle")
        if not (isinstance(self.width, int) and self.width >= 2):
            raise InputError(f"{where}: width = {self.width}: the container must be at least 2 diameters wide")
        if not (isinstance(self.depth, int) and self.depth >= 1):
            raise InputError(f"{where}: depth = {self.depth}: the container must be at least 1 diameter deep")
        if not (math.isfinite(self.size_sd) and 0.0 <= self.size_sd <= 0.3):
            raise InputError(f"{where}: size_sd = {self.size_sd}: the relative standard deviation of the diameters "
                             "must lie in [0, 0.3] (the smallest class stays above a quarter of the mean)")
        if not (isinstance(self.seed, int) and self.seed >= 0):
            raise InputError(f"{where}: seed = {self.seed}: a seed is an integer >= 0")
        if not (isinstance(self.classes, int) and self.classes >= 1):
            raise InputError(f"{where}: classes = {self.classes}: the size distribution needs at least one class")
        if not 0.05 <= self.insert_fraction <= 0.45:
            raise InputError(f"{where}: insert_fraction = {self.insert_fraction}: random insertion without "
                             "overlap reaches solid fractions in [0.05, 0.45]")
        self._check_container(where, min_gap=1.0 + 2.5 * self.size_sd)
        if self.container == "walls" and self.depth < 2:
            raise InputError(f"{where}: a poured bed between side walls needs a depth of at least 2 diameters "
                             "(or the gap container for a single row)")
        self.material.radius
        if self.particles > self.capacity:
            raise InputError(f"{where}: {self.particles} particles do not fit: a {self.width} x {self.depth} "
                             f"container holds at most {self.capacity} in a bed up to {MAX_POURED_HEIGHT} "
                             "diameters high")

    @property
    def planar(self) -> bool:
        return False

    @property
    def from_surface(self) -> bool:
        """Impacts take their height from the settled surface (it is random)."""
        return True

    @property
    def columns(self) -> tuple[int, int]:
        return self.width, self.depth

    @property
    def label(self) -> str:
        lab = f"{self.material.name}-poured{self.particles}-{self.width}x{self.depth}"
        if self.size_sd:
            lab += f"-sd{self.size_sd:g}"
        if self.seed != 1:
            lab += f"-seed{self.seed}"
        return lab + self._label_tail()

    @property
    def n_particles(self) -> int:
        return self.particles

    @property
    def layers(self) -> None:
        return None

    @property
    def stacking(self) -> str:
        return "poured"

    def diameters(self) -> list[float]:
        return normal_classes(self.d, self.size_sd * self.d, self.classes if self.size_sd else 1)

    def box(self) -> tuple[float, float, float, float]:
        d = self.d
        if self.container == "gap":
            return 0.0, self.width * d, -0.5 * self.gap * d, 0.5 * self.gap * d
        return 0.0, self.width * d, 0.0, self.depth * d

    @property
    def _mean_volume(self) -> float:
        return float(np.mean([math.pi / 6.0 * x ** 3 for x in self.diameters()]))

    @property
    def capacity(self) -> int:
        """How many particles the container holds at a random close packing (0.64) up to
        MAX_POURED_HEIGHT diameters."""
        xlo, xhi, ylo, yhi = self.box()
        return int(0.64 * (xhi - xlo) * (yhi - ylo) * MAX_POURED_HEIGHT * self.d / self._mean_volume)

    @property
    def top_z(self) -> float:
        """Top of the insertion region [m] (the bed settles below it)."""
        xlo, xhi, ylo, yhi = self.insert_region()[:4]
        area = (xhi - xlo) * (yhi - ylo)
        return self.insert_region()[4] + self.particles * self._mean_volume / (self.insert_fraction * area)

    def insert_region(self) -> tuple[float, float, float, float, float]:
        """(xlo, xhi, ylo, yhi, zlo) of the insertion region: inside the walls by the largest radius."""
        xlo, xhi, ylo, yhi = self.box()
        rmax = 0.5 * max(self.diameters())
        mx, my = self.margins(rmax)
        return xlo + mx, xhi - mx, ylo + my, yhi - my, rmax

    def seeds(self) -> list[int]:
        """Distinct prime seeds for the templates, the distribution and the insertion."""
        out, n = [], 10007 + 1000 * self.seed
        for _ in range(len(self.diameters()) + 2):
            n = _prime_at_least(n)
            out.append(n)
            n += 1
        return out

    def create_atoms_include(self, atom_type: int = 1, pour_steps: int = 1, damping: float = 0.0,
                             gravity: float = 9.81, relax_steps: int = 0, relax_gravity: float = 9.81,
                             pour_friction: str | None = None) -> str:
        """The pour (LIGGGHTS commands): stock hertz, templates, insertion, ``pour_steps`` under
        ``gravity`` with a drag ``damping`` [kg/s], then (``relax_steps`` > 0) as many steps under
        a gravity lowered geometrically from ``gravity`` to ``relax_gravity``, with the same drag and
        law, so that the contacts of a pour under a gravity stronger than the settling's unload
        quasi-statically (released at once, they would spring apart); then the pour's
        fixes removed and the settling's own law and walls restored (``${contact_model}``).
        ``pour_friction``: a ``fix mat_coefficientFriction ...`` line the pour runs with instead of
        the materials' (a looser or denser bed); the deck's ``${materials}`` are included again after it."""
        diam = self.diameters()
        seeds = self.seeds()
        xlo, xhi, ylo, yhi, zlo = self.insert_region()
        zhi = self.top_z
        hertz = "model hertz tangential history"
        lines = [f"# {self.label}: {self.particles} particles of {self.material.name} poured at random (seed "
                 f"{self.seed}), diameters N({self.d!r}, {self.size_sd * self.d!r}) in {len(diam)} classes",
                 "# the pour: LIGGGHTS's elastic hertz law (no contact can yield) with a drag",
                 f"pair_style     gran {hertz}", "pair_coeff     * *"]
        if pour_friction:
            lines += ["# the pour's own friction (the bed's porosity follows it)", pour_friction]
        for w in self.walls():
            lines += [f"unfix          {w.name}", w.fix().replace("${contact_model}", hertz)]
        names = []
        # volume_limit (here and on the region): LIGGGHTS refuses templates below 1e-12 m^3 and regions below
        # 1e-10 m^3 unless told (micron particles)
        for i, (x, sd) in enumerate(zip(diam, seeds)):
            names.append(f"pour_t{i}")
            lines.append(f"fix            pour_t{i} all particletemplate/sphere {sd} atom_type {atom_type} "
                         f"density constant {self.material.rho!r} volume_limit 1e-24 radius constant {0.5 * x!r}")
        frac = " ".join(f"{n} {1.0 / len(diam)!r}" for n in names)
        lines += [f"fix            pour_dist all particledistribution/discrete/numberbased {seeds[-2]} "
                  f"{len(diam)} {frac}",
                  f"region         pour_region block {xlo!r} {xhi!r} {ylo!r} {yhi!r} {zlo!r} {zhi!r} "
                  "units box volume_limit 1e-24",
                  f"fix            pour all insert/pack seed {seeds[-1]} distributiontemplate pour_dist "
                  f"maxattempt 10000 vel constant 0.0 0.0 0.0 insert_every once overlapcheck yes all_in yes "
                  f"particles_in_region {self.particles} region pour_region ntry_mc 100000",
                  f"fix            pour_grav all gravity {gravity!r} vector 0 0 -1",
                  "fix            pour_integr all nve/sphere",
                  f"fix            pour_drag all viscous {damping!r}",
                  "thermo_style   custom step time atoms ke",
                  f"thermo         {max(1, int(pour_steps) // 50)}",
                  f"run            {int(pour_steps)}"]
        if relax_steps > 0:
            # geometric ramp from the pour's gravity to the settling's over the relax_steps (the stage's length)
            ratio = relax_gravity / gravity
            lines += ["# the pour ran under a stronger gravity: it is lowered step by step to the settling's "
                      "(geometric ramp), so that the contacts unload quasi-statically to the settling's weight",
                      "unfix          pour_grav",
                      f"variable       pour_g equal {gravity!r}*exp({math.log(ratio)!r}"
                      f"*(step-{int(pour_steps)})/{int(relax_steps)})",
                      "fix            pour_grav all gravity v_pour_g vector 0 0 -1",
                      f"run            {int(relax_steps)}"]
        lines += ["unfix          pour_drag", "unfix          pour_integr", "unfix          pour_grav",
                  "unfix          pour", "unfix          pour_dist",
                  "# what motion the pour left (its spin: the settling may not integrate rotation) is removed",
                  "velocity       all set 0.0 0.0 0.0 units box",
                  "set            group all omegax 0.0 omegay 0.0 omegaz 0.0"]
        lines += [f"unfix          {n}" for n in names]
        if pour_friction:
            lines += ["include        ${materials}   # the materials' own friction again"]
        lines += ["# at rest: the settling's own law takes over (every contact on its virgin curve)",
                  "pair_style     gran ${contact_model}", "pair_coeff     * *"]
        for w in self.walls():
            lines += [f"unfix          {w.name}", w.fix()]
        lines.append("reset_timestep 0   # the settling counts from here (its contact compute wants step 0)")
        return "\n".join(lines) + "\n"

    def impact_xy(self, case: int, incident: Material, chosen: tuple[float, float] | None = None
                  ) -> tuple[float, float]:
        """Where over a poured bed an incident comes down: case 0 over the middle of the container,
        case k >= 1 over the k-th random point (seeded by the bed's seed and k), uniform over the
        container's floor kept an incident radius from the walls, unless ``chosen`` gives the point
        (fractions of the container's width and depth, each in [0, 1]; config impacts.points). The
        height follows from the settled surface (:func:`liggghts_inputs.surface.first_touch`)."""
        if not (isinstance(case, int) and case >= 0):
            raise InputError(f"bed {self.label}: impact point {case!r}: on a poured bed, 0 is the middle and "
                             "k >= 1 the k-th random point")
        xlo, xhi, ylo, yhi = self.box()
        mx, my = self.margins(incident.radius)
        if xhi - xlo < 2 * mx or yhi - ylo < 2 * my:
            raise InputError(f"bed {self.label}: the incident ({incident.d!r} m) is larger than the container is wide")
        if chosen is not None:
            fx, fy = (float(c) for c in chosen)
            if not (0.0 <= fx <= 1.0 and 0.0 <= fy <= 1.0):
                raise InputError(f"bed {self.label}: impact point {case} at ({fx}, {fy}): a chosen point is given "
                                 "as fractions of the container's width and depth, each in [0, 1]")
            x, y = xlo + fx * (xhi - xlo), ylo + fy * (yhi - ylo)
            if mx and not xlo + mx <= x <= xhi - mx or my and not ylo + my <= y <= yhi - my:
                raise InputError(f"bed {self.label}: impact point {case} at ({fx}, {fy}): the incident would touch "
                                 "a side wall there")
            return x, y
        if case == 0:
            return 0.5 * (xlo + xhi), 0.5 * (ylo + yhi)
        rng = np.random.default_rng([self.seed, case])
        return float(rng.uniform(xlo + mx, xhi - mx)), float(rng.uniform(ylo + my, yhi - my))

    def impact_point(self, case: int, incident: Material, chosen=None) -> tuple[float, float, float]:
        """Checks the point (:meth:`impact_xy`); the height is the settled surface's (None here)."""
        x, y = self.impact_xy(case, incident, chosen)
        return x, y, None


#: the highest poured bed, in mean diameters (a bound of what the container is asked to hold)
MAX_POURED_HEIGHT = 200
