"""The two-body collision model of thesis section 2.1 and Appendix A.

The maximum contact force F follows from the energy balance at the end of the
approach, elastic (eq A.1):

    Q_k + Q_A,a(F) = Q_e(F)

or elastic-plastic (eq A.7):

    Q_k + Q_A,a(F) = Q_el + Q_pe(F) + Q_p(F)

and the coefficient of restitution from eq 2.5,

    e^2 = 1 - (Q_p + (Q_A,r - Q_A,a)) / Q_k,

with the net adhesion energy of eq A.4. These energy terms are the model's own
(Thornton & Ning's), not the exact integrals of the DEM force law (eqs 4.8-4.19);
the restitution figure shows how far the two differ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair

#: constant of the net adhesion energy, eq A.4
NET_ADHESION_CONSTANT = 7.09


def _bisect(f, lo: float, hi: float, rel: float = 1e-13) -> float:
    flo = f(lo)
    while f(hi) * flo > 0:  # widen until the root is bracketed
        hi *= 2.0
    for _ in range(300):
        mid = 0.5 * (lo + hi)
        if (f(mid) > 0) == (flo > 0):
            lo = mid
        else:
            hi = mid
        if hi - lo <= rel * hi:
            break
    return 0.5 * (lo + hi)


def kinetic_energy(pair: Pair, v: float) -> float:
    """Q_k = m* v^2 / 2 (eq A.2)."""
    return 0.5 * pair.mstar * v**2


def adhesion_approach_elastic(pair: Pair, F: float) -> float:
    """Q_A,a = Gamma pi (R* F / ((4/3) E*))^(2/3) (eq A.3)."""
    return pair.Gamma * math.pi * (pair.Rstar * F / (4.0 / 3.0 * pair.Estar)) ** (2.0 / 3.0)


def elastic_energy(pair: Pair, F: float) -> float:
    """Q_e = (2/5) F^(5/3) / ((4/3) E*)^(2/3) / R*^(1/3) (eq A.6)."""
    return 0.4 * F ** (5.0 / 3.0) / ((4.0 / 3.0 * pair.Estar) ** (2.0 / 3.0) * pair.Rstar ** (1.0 / 3.0))


def adhesion_approach_plastic(pair: Pair, F: float) -> float:
    """Q_A,a = Gamma pi ((pi R* y / (2 E*))^2 + (F - F_el)/(pi y)) (eq A.8)."""
    F_el = theory.elastic_limit_force(pair)
    return (
        pair.Gamma
        * math.pi
        * ((math.pi * pair.Rstar * pair.y / (2 * pair.Estar)) ** 2 + (F - F_el) / (math.pi * pair.y))
    )


def elastic_energy_limit(pair: Pair) -> float:
    """Q_el = (2/5) (2/3)^5 pi^5 R*^3 y^5 / ((4/3) E*)^4 (eq A.10)."""
    return 0.4 * (2.0 / 3.0) ** 5 * math.pi**5 * pair.Rstar**3 * pair.y**5 / (4.0 / 3.0 * pair.Estar) ** 4


def elastic_energy_plastic(pair: Pair, F: float) -> float:
    """Q_pe = delta_el (F - F_el) / 2 (eq A.11)."""
    return 0.5 * theory.elastic_limit_overlap(pair) * (F - theory.elastic_limit_force(pair))


def plastic_energy(pair: Pair, F: float) -> float:
    """Q_p = (F - F_el)^2 / (2 pi R* y) (eq A.12)."""
    return (F - theory.elastic_limit_force(pair)) ** 2 / (2.0 * math.pi * pair.Rstar * pair.y)


def net_adhesion_energy(pair: Pair, R_c: float) -> float:
    """Q_A,r - Q_A,a = 7.09 (R_c^4 Gamma^5 / E*^2)^(1/3) (eq A.4)."""
    return NET_ADHESION_CONSTANT * (R_c**4 * pair.Gamma**5 / pair.Estar**2) ** (1.0 / 3.0)


@dataclass(frozen=True)
class TwoBodyResult:
    """Outcome of the two-body model at one impact speed."""

    v: float  #: relative normal impact speed [m/s]
    F_max: float  #: maximum contact force [N]
    plastic: bool  #: whether F_max exceeds F_el
    R_c: float  #: contact radius of curvature used in eq A.4 [m]
    Q_k: float  #: kinetic energy [J] (eq A.2)
    Q_p: float  #: plastic dissipation [J] (eq A.12)
    Q_adh_net: float  #: net adhesion energy [J] (eq A.4)
    e: float  #: coefficient of restitution (eq 2.5), 0 when it sticks
    v1_rebound: float  #: incident body after impact [m/s] (eq 2.6, v_2i = 0)
    v2_rebound: float  #: target body after impact [m/s] (eq 2.7)


def collide(pair: Pair, v: float, v2: float = 0.0) -> TwoBodyResult:
    """Solve the two-body model for an incident speed ``v`` of body a onto body b.

    Parameters
    ----------
    pair : Pair   the two bodies; C_m = m_b/m_a (a wall: C_m = inf)
    v : float     incident speed of body a [m/s], > 0
    v2 : float    speed of body b [m/s] (eq 2.7)
    """
    if not v > 0:
        raise ValueError(f"impact speed v = {v} m/s: must be > 0")
    vi = v - v2
    Qk = kinetic_energy(pair, vi)
    F_el = theory.elastic_limit_force(pair)

    def elastic_balance(F):
        return Qk + adhesion_approach_elastic(pair, F) - elastic_energy(pair, F)

    F = _bisect(elastic_balance, 0.0, max(F_el, 1e-12))
    plastic = F > F_el
    if plastic:

        def plastic_balance(F):
            return (
                Qk
                + adhesion_approach_plastic(pair, F)
                - elastic_energy_limit(pair)
                - elastic_energy_plastic(pair, F)
                - plastic_energy(pair, F)
            )

        F = _bisect(plastic_balance, F_el, 2.0 * F_el)
        delta_max = theory.elastic_limit_overlap(pair) + (F - F_el) / (math.pi * pair.y * pair.Rstar)
        a = math.sqrt(pair.Rstar * delta_max)
        R_c = 4.0 * pair.Estar * a**3 / (3.0 * F)
        Qp = plastic_energy(pair, F)
    else:
        R_c, Qp = pair.Rstar, 0.0
    Qa = net_adhesion_energy(pair, R_c) if pair.Gamma > 0 else 0.0
    e2 = 1.0 - (Qp + Qa) / Qk
    e = math.sqrt(e2) if e2 > 0 else 0.0
    cm = pair.mass_ratio
    frac1 = 1.0 if math.isinf(cm) else cm / (1.0 + cm)
    frac2 = 0.0 if math.isinf(cm) else 1.0 / (1.0 + cm)
    return TwoBodyResult(
        v=v,
        F_max=F,
        plastic=plastic,
        R_c=R_c,
        Q_k=Qk,
        Q_p=Qp,
        Q_adh_net=Qa,
        e=e,
        v1_rebound=v - (1 + e) * frac1 * vi,
        v2_rebound=v2 + (1 + e) * frac2 * vi,
    )
