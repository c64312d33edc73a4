"""Lattice beds (:class:`Bed`): the thesis's planar beds (thesis 4.2, Fig 4.3) and lattices of any
depth, perfect or imperfect, with their impact cases (thesis Figs 3.16, 4.6) and the LIGGGHTS include
that creates their atoms (liggghts_inputs/beds/__init__.py names the beds)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from liggghts_inputs.beds.container import Container
from liggghts_inputs.physics.materials import InputError, Material

#: impact cases of thesis Fig 3.16 / 4.6: local impact angle alpha [deg]
CASE_ANGLE_DEG = {1: 90.0, 2: 60.0, 3: 75.0}
STACKINGS = ("orthorhombic", "rectangular")


# long: one lattice bed's geometry (sizes, sites, targets, impact points, its include) from the same dozen
#   fields; its methods are short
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
                raise InputError(
                    f"{where}: {name} = {val}: an imperfect lattice's tolerance must lie in "
                    f"[0, {top:g}] (a fraction of the diameter; a larger size scatter is a "
                    "different bed, not a lattice)"
                )
        if not (isinstance(self.seed, int) and self.seed >= 0):
            raise InputError(f"{where}: seed = {self.seed}: a seed is an integer >= 0")
        if self.imperfect and (self.container == "periodic" or self.depth != 1 or self.stacking != "orthorhombic"):
            raise InputError(
                f"{where}: an imperfect lattice is a planar orthorhombic bed between walls (or in the gap container)"
            )
        if self.jitter and self.container != "gap":
            raise InputError(
                f"{where}: jitter = {self.jitter}: out-of-plane positions need the gap container (front and back walls)"
            )
        self._check_container(where, min_gap=float(self.diameters().max()) / self.d if self.imperfect else 1.0)
        if self.container == "periodic" and self.depth > 1 and self.stacking == "orthorhombic" and self.depth % 2:
            raise InputError(
                f"{where}: a periodic close-packed bed needs an even depth (its rows alternate), not {self.depth}"
            )
        _ = self.material.radius  # a bed particle must have a diameter (InputError otherwise)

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
            if k == 0:  # the bottom row: from the left wall, each touching its left neighbour
                x = r[0] + eps + np.concatenate([[0.0], np.cumsum(gaps)])
            else:  # in the hollows of the row below (a full row: its ends at the walls)
                hollows = 0.5 * (p[below[:-1], 0] + p[below[1:], 0])
                x = hollows if k % 2 else np.concatenate([[r[0] + eps], hollows, [width - r[-1] - eps]])
                for j in range(1, len(row)):  # no overlap with the left neighbour ...
                    x[j] = max(x[j], x[j - 1] + gaps[j - 1])
                x[-1] = min(x[-1], width - r[-1] - eps)  # ... nor with the right wall
                for j in range(len(row) - 2, -1, -1):
                    x[j] = min(x[j], x[j + 1] - gaps[j])
            p[row, 0] = x
            z = 0.5 * diam[row] + eps
            if below is not None:  # the lowest height that overlaps no sphere of the row below
                dx = p[row, 0][:, None] - p[below, 0][None, :]
                dy = ys[row][:, None] - p[below, 1][None, :]
                h2 = (0.5 * (diam[below][None, :] + diam[row][:, None]) + eps) ** 2 - dx**2 - dy**2
                z = np.maximum(
                    z, np.max(np.where(h2 > 0, p[below, 2][None, :] + np.sqrt(np.clip(h2, 0, None)), 0.0), axis=1)
                )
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
            return 0.0, xhi, -d, d  # no wall in y: the planar bed keeps itself in y = 0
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
            raise InputError(
                f"bed {self.label}: too narrow for impact case {case} (the incident particle "
                "must come down over the top layer, inside the container)"
            )
        dz = math.sqrt(contact**2 - dx**2)
        return xt + dx, yt, zt + dz

    def case_offset(self, case: int) -> float:
        """The impact point's offset along x from the target's centre for case 1, 2 or 3 [m]."""
        r = 0.5 * self.d
        return {1: 0.0, 2: r, 3: 2.0 * r * math.cos(math.radians(CASE_ANGLE_DEG[3]))}[case]

    def create_atoms_include(self, atom_type: int = 1) -> str:
        """LIGGGHTS commands creating the bed's particles (one `create_atoms single` each; an
        imperfect lattice's diameters one `set atom` each: the bed's atoms are created first, ids 1..n)."""
        lines = [
            f"# {self.label}: {self.n_particles} particles of {self.material.name}, "
            f"container {self.container_width!r} m x {self.container_depth!r} m"
        ]
        lines += [
            f"create_atoms {atom_type} single {float(x)!r} {float(y)!r} {float(z)!r} units box"
            for x, y, z in self.positions()
        ]
        lines.append(f"set type {atom_type} diameter {self.d!r} density {self.material.rho!r}")
        if self.imperfect:
            lines += [
                f"set atom {i + 1} diameter {float(di)!r} density {self.material.rho!r}"
                for i, di in enumerate(self.diameters())
            ]
        return "\n".join(lines) + "\n"
