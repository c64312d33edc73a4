"""Beds poured at random (:class:`PouredBed`): LIGGGHTS's own insertion with a seed and a normal size
distribution (mean and standard deviation), then settled (liggghts_inputs/beds/__init__.py names the beds)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from liggghts_inputs.beds.container import Container
from liggghts_inputs.physics.materials import InputError, Material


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


@functools.cache
def _normal_classes(mean: float, sd: float, k: int) -> tuple[float, ...]:
    if sd == 0.0:
        return (mean,)
    from math import erf, exp, pi, sqrt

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


# long: one poured bed's geometry and its pour (classes, capacity, insertion, impact points, its include); its
#   methods are short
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
            raise InputError(
                f"{where}: size_sd = {self.size_sd}: the relative standard deviation of the diameters "
                "must lie in [0, 0.3] (the smallest class stays above a quarter of the mean)"
            )
        if not (isinstance(self.seed, int) and self.seed >= 0):
            raise InputError(f"{where}: seed = {self.seed}: a seed is an integer >= 0")
        if not (isinstance(self.classes, int) and self.classes >= 1):
            raise InputError(f"{where}: classes = {self.classes}: the size distribution needs at least one class")
        if not 0.05 <= self.insert_fraction <= 0.45:
            raise InputError(
                f"{where}: insert_fraction = {self.insert_fraction}: random insertion without "
                "overlap reaches solid fractions in [0.05, 0.45]"
            )
        self._check_container(where, min_gap=1.0 + 2.5 * self.size_sd)
        if self.container == "walls" and self.depth < 2:
            raise InputError(
                f"{where}: a poured bed between side walls needs a depth of at least 2 diameters "
                "(or the gap container for a single row)"
            )
        _ = self.material.radius  # a bed particle must have a diameter (InputError otherwise)
        if self.particles > self.capacity:
            raise InputError(
                f"{where}: {self.particles} particles do not fit: a {self.width} x {self.depth} "
                f"container holds at most {self.capacity} in a bed up to {MAX_POURED_HEIGHT} "
                "diameters high"
            )

    @property
    def planar(self) -> bool:
        return False

    @property
    def deposition(self) -> dict | None:
        """How a grown bed was made (:class:`~liggghts_inputs.beds.deposited.DepositedBed`); None: poured."""
        return None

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
        return float(np.mean([math.pi / 6.0 * x**3 for x in self.diameters()]))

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

    # long: the pour's include is one LIGGGHTS script, written top to bottom in the order the engine reads it
    def create_atoms_include(
        self,
        atom_type: int = 1,
        pour_steps: int = 1,
        damping: float = 0.0,
        gravity: float = 9.81,
        relax_steps: int = 0,
        relax_gravity: float = 9.81,
        pour_friction: str | None = None,
    ) -> str:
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
        lines = [
            f"# {self.label}: {self.particles} particles of {self.material.name} poured at random (seed "
            f"{self.seed}), diameters N({self.d!r}, {self.size_sd * self.d!r}) in {len(diam)} classes",
            "# the pour: LIGGGHTS's elastic hertz law (no contact can yield) with a drag",
            f"pair_style     gran {hertz}",
            "pair_coeff     * *",
        ]
        if pour_friction:
            lines += ["# the pour's own friction (the bed's porosity follows it)", pour_friction]
        for w in self.walls():
            lines += [f"unfix          {w.name}", w.fix().replace("${contact_model}", hertz)]
        names = []
        # volume_limit (here and on the region): LIGGGHTS refuses templates below 1e-12 m^3 and regions below
        # 1e-10 m^3 unless told (micron particles)
        for i, (x, sd) in enumerate(zip(diam, seeds)):
            names.append(f"pour_t{i}")
            lines.append(
                f"fix            pour_t{i} all particletemplate/sphere {sd} atom_type {atom_type} "
                f"density constant {self.material.rho!r} volume_limit 1e-24 radius constant {0.5 * x!r}"
            )
        frac = " ".join(f"{n} {1.0 / len(diam)!r}" for n in names)
        lines += [
            f"fix            pour_dist all particledistribution/discrete/numberbased {seeds[-2]} {len(diam)} {frac}",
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
            f"run            {int(pour_steps)}",
        ]
        if relax_steps > 0:
            # geometric ramp from the pour's gravity to the settling's over the relax_steps (the stage's length)
            ratio = relax_gravity / gravity
            lines += [
                "# the pour ran under a stronger gravity: it is lowered step by step to the settling's "
                "(geometric ramp), so that the contacts unload quasi-statically to the settling's weight",
                "unfix          pour_grav",
                f"variable       pour_g equal {gravity!r}*exp({math.log(ratio)!r}"
                f"*(step-{int(pour_steps)})/{int(relax_steps)})",
                "fix            pour_grav all gravity v_pour_g vector 0 0 -1",
                f"run            {int(relax_steps)}",
            ]
        lines += [
            "unfix          pour_drag",
            "unfix          pour_integr",
            "unfix          pour_grav",
            "unfix          pour",
            "unfix          pour_dist",
            "# what motion the pour left (its spin: the settling may not integrate rotation) is removed",
            "velocity       all set 0.0 0.0 0.0 units box",
            "set            group all omegax 0.0 omegay 0.0 omegaz 0.0",
        ]
        lines += [f"unfix          {n}" for n in names]
        if pour_friction:
            lines += ["include        ${materials}   # the materials' own friction again"]
        lines += [
            "# at rest: the settling's own law takes over (every contact on its virgin curve)",
            "pair_style     gran ${contact_model}",
            "pair_coeff     * *",
        ]
        for w in self.walls():
            lines += [f"unfix          {w.name}", w.fix()]
        lines.append("reset_timestep 0   # the settling counts from here (its contact compute wants step 0)")
        return "\n".join(lines) + "\n"

    def impact_xy(
        self, case: int, incident: Material, chosen: tuple[float, float] | None = None
    ) -> tuple[float, float]:
        """Where over a poured bed an incident comes down: case 0 over the middle of the container,
        case k >= 1 over the k-th random point (seeded by the bed's seed and k), uniform over the
        container's floor kept an incident radius from the walls, unless ``chosen`` gives the point
        (fractions of the container's width and depth, each in [0, 1]; config impacts.points). The
        height follows from the settled surface (:func:`liggghts_inputs.beds.surface.first_touch`)."""
        if not (isinstance(case, int) and case >= 0):
            raise InputError(
                f"bed {self.label}: impact point {case!r}: on a poured bed, 0 is the middle and "
                "k >= 1 the k-th random point"
            )
        xlo, xhi, ylo, yhi = self.box()
        mx, my = self.margins(incident.radius)
        if xhi - xlo < 2 * mx or yhi - ylo < 2 * my:
            raise InputError(f"bed {self.label}: the incident ({incident.d!r} m) is larger than the container is wide")
        if chosen is not None:
            fx, fy = (float(c) for c in chosen)
            if not (0.0 <= fx <= 1.0 and 0.0 <= fy <= 1.0):
                raise InputError(
                    f"bed {self.label}: impact point {case} at ({fx}, {fy}): a chosen point is given "
                    "as fractions of the container's width and depth, each in [0, 1]"
                )
            x, y = xlo + fx * (xhi - xlo), ylo + fy * (yhi - ylo)
            if mx and not xlo + mx <= x <= xhi - mx or my and not ylo + my <= y <= yhi - my:
                raise InputError(
                    f"bed {self.label}: impact point {case} at ({fx}, {fy}): the incident would touch a side wall there"
                )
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
