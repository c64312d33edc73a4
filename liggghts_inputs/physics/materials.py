"""Materials and contact pairs.

A :class:`Material` holds the properties of thesis Appendix C; a :class:`Pair`
combines two bodies (sphere-sphere, or sphere-wall with ``wall=True``) into the
effective quantities of thesis eqs 2.3, 4.6 and 4.7 and the project's mixing
rules (docs/decisions.md).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, fields

NAME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")

#: y = YIELD_PRESSURE_FACTOR * sigma_y, the limiting contact pressure (thesis 4.1.1)
YIELD_PRESSURE_FACTOR = 1.59


class InputError(ValueError):
    """Bad input: says what is wrong and where, raised before any run starts."""


@dataclass(frozen=True)
class Material:
    """One material (thesis Appendix C).

    Parameters
    ----------
    name : str     letters, digits, '_' (used in paths and deck file names)
    E : float      Young's modulus [Pa]
    nu : float     Poisson ratio [-]
    sigma_y : float yield stress [Pa]
    rho : float    density [kg/m^3]
    gamma : float  surface free energy [J/m^2]
    mu : float     friction coefficient [-]
    d : float or None  particle diameter [m]; None for a wall-only material
    mu_r : float   rolling friction coefficient [-]: LIGGGHTS's epsd2 rolling resistance, its torque
                   limited to mu_r R* |F_n| (0: none, the thesis; needs the thesis law with
                   ``tangential: history`` and spin, :func:`check_rolling`)
    """

    name: str
    E: float
    nu: float
    sigma_y: float
    rho: float
    gamma: float
    mu: float
    d: float | None = None
    mu_r: float = 0.0

    def __post_init__(self):
        where = f"material {self.name!r}"
        if not isinstance(self.name, str) or not NAME_RE.match(self.name):
            raise InputError(
                f"{where}: a material name must be letters, digits and '_' "
                "starting with a letter (it becomes part of file names)"
            )
        checks = [
            (self.E > 0, f"E = {self.E} Pa: Young's modulus must be > 0"),
            (-1.0 < self.nu < 0.5, f"nu = {self.nu}: Poisson ratio must lie in (-1, 0.5)"),
            (self.sigma_y > 0, f"sigma_y = {self.sigma_y} Pa: yield stress must be > 0"),
            (self.rho > 0, f"rho = {self.rho} kg/m^3: density must be > 0"),
            (self.gamma >= 0, f"gamma = {self.gamma} J/m^2: surface energy must be >= 0"),
            (self.mu >= 0, f"mu = {self.mu}: friction coefficient must be >= 0"),
            (self.d is None or self.d > 0, f"d = {self.d} m: diameter must be > 0"),
            (self.mu_r >= 0, f"mu_r = {self.mu_r}: rolling friction coefficient must be >= 0"),
        ]
        for ok, msg in checks:
            if not (isinstance(ok, bool) and ok):
                raise InputError(f"{where}: {msg}")

    @property
    def radius(self) -> float:
        if self.d is None:
            raise InputError(f"material {self.name!r} has no diameter d: it can only be a wall")
        return 0.5 * self.d

    @property
    def mass(self) -> float:
        """Mass of one sphere [kg]."""
        return self.rho * math.pi * self.d**3 / 6.0

    def as_dict(self) -> dict:
        # its fields are scalars: a flat copy is dataclasses.asdict's result, without its deep copy
        # (called for every run's parameters, thousands of times in a dry run); mu_r only when on,
        # so that a run without rolling resistance keeps the record it had before mu_r existed
        return {f.name: getattr(self, f.name) for f in fields(self) if f.name != "mu_r" or self.mu_r}


@dataclass(frozen=True)
class Pair:
    """Two bodies in contact: sphere ``a`` and sphere or wall ``b``.

    Effective quantities: R* (eq 4.6; wall: R_a), m* (eq 2.3; wall: m_a),
    E* (eq 4.7), y = 1.59 min(sigma_y) (docs/decisions.md), Gamma = 2 sqrt(gamma_a gamma_b)
    (Appendix A), mu = min(mu_a, mu_b) unless overridden.
    """

    a: Material
    b: Material
    wall: bool = False
    mu_override: float | None = None

    def __post_init__(self):
        _ = self.a.radius  # the first body is always a sphere (InputError without a diameter)
        if not self.wall:
            _ = self.b.radius

    @property
    def label(self) -> str:
        return f"{self.a.name}-{self.b.name}"

    @property
    def Rstar(self) -> float:
        if self.wall:
            return self.a.radius
        ra, rb = self.a.radius, self.b.radius
        return ra * rb / (ra + rb)

    @property
    def mstar(self) -> float:
        if self.wall:
            return self.a.mass
        ma, mb = self.a.mass, self.b.mass
        return ma * mb / (ma + mb)

    @property
    def Estar(self) -> float:
        return 1.0 / ((1 - self.a.nu**2) / self.a.E + (1 - self.b.nu**2) / self.b.E)

    @property
    def y(self) -> float:
        return YIELD_PRESSURE_FACTOR * min(self.a.sigma_y, self.b.sigma_y)

    @property
    def Gamma(self) -> float:
        return 2.0 * math.sqrt(self.a.gamma * self.b.gamma)

    @property
    def mu(self) -> float:
        return self.mu_override if self.mu_override is not None else min(self.a.mu, self.b.mu)

    @property
    def mass_ratio(self) -> float:
        """C_m = m_b / m_a (infinite for a wall)."""
        return math.inf if self.wall else self.b.mass / self.a.mass


def rolling_on(materials) -> bool:
    """Whether any of ``materials`` has rolling resistance (mu_r > 0): the decks then run LIGGGHTS's
    epsd2 rolling model beside the thesis law (liggghts_inputs.engine.includes.materials_include)."""
    return any(m.mu_r > 0 for m in materials)
