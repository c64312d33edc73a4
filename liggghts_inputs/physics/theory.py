"""Hertz theory and the thesis contact law, in closed form.

These are the analytic pieces the summaries and tests compare the engine
with. Equation numbers are the thesis's (Gaebler 2007); symbols as in docs/decisions.md.
All functions take SI units and a :class:`~liggghts_inputs.physics.materials.Pair`.
"""

from __future__ import annotations

import math

import numpy as np

from liggghts_inputs.physics.materials import Pair

#: exact constant of the Hertz contact time, tau = 2.9432 (m*^2/(k_c^2 v))^(1/5) (eq 4.4)
HERTZ_TIME_CONSTANT = 2.9432
#: F_adh = ADHESION_FACTOR pi R_c Gamma (eq 4.17)
ADHESION_FACTOR = 1.5


def hertz_k(pair: Pair, R: float | None = None) -> float:
    """k = (4/3) E* sqrt(R) [N/m^1.5] (eq 4.12); R defaults to R*."""
    return 4.0 / 3.0 * pair.Estar * math.sqrt(pair.Rstar if R is None else R)


def hertz_max_overlap(pair: Pair, v: float) -> float:
    """delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) [m] of an elastic impact at speed v."""
    return (15.0 * pair.mstar * v**2 / (16.0 * pair.Estar * math.sqrt(pair.Rstar))) ** 0.4


def hertz_contact_time(pair: Pair, v: float) -> float:
    """tau = 2.9432 (m*^2 / (k_c^2 v))^(1/5), k_c = (16/15) E* sqrt(R*) [s] (eqs 4.4, 4.5).

    Equal to 2.9432 delta_max / v.
    """
    if not v > 0:
        raise ValueError(f"impact speed v = {v} m/s: must be > 0")
    kc = 16.0 / 15.0 * pair.Estar * math.sqrt(pair.Rstar)
    return HERTZ_TIME_CONSTANT * (pair.mstar**2 / (kc**2 * v)) ** 0.2


def elastic_limit_overlap(pair: Pair) -> float:
    """delta_el = (pi y / (2 E*))^2 R* [m] (eq 4.8)."""
    return (math.pi * pair.y / (2.0 * pair.Estar)) ** 2 * pair.Rstar


def elastic_limit_force(pair: Pair) -> float:
    """F_el = k delta_el^(3/2) [N] (eq 4.14)."""
    return hertz_k(pair) * elastic_limit_overlap(pair) ** 1.5


def limiting_elastic_velocity(pair: Pair) -> float:
    """v_i,el of eq 4.20 [m/s]: the highest relative speed without yield.

    v = pi^2 / (2 sqrt(10 rho_1)) y^(5/2) / E*^2 (R_2/(R_1+R_2))^(3/2) sqrt((1+C_m)/C_m),
    with body 1 the incident sphere; for a wall R_2/(R_1+R_2) -> 1 and C_m -> inf.
    """
    a = pair.a
    geom = 1.0 if pair.wall else pair.b.radius / (a.radius + pair.b.radius)
    cm = pair.mass_ratio
    mass_term = 1.0 if math.isinf(cm) else math.sqrt((1.0 + cm) / cm)
    return math.pi**2 / (2.0 * math.sqrt(10.0 * a.rho)) * pair.y**2.5 / pair.Estar**2 * geom**1.5 * mass_term


def loading_force(pair: Pair, delta):
    """Virgin loading: k delta^(3/2) to delta_el (eq 4.9), then F_el + pi y R* (delta - delta_el) (eq 4.13)."""
    delta = np.asarray(delta, dtype=float)
    d_el = elastic_limit_overlap(pair)
    k = hertz_k(pair)
    d = np.clip(delta, 0.0, None)
    return np.where(d <= d_el, k * d**1.5, k * d_el**1.5 + math.pi * pair.y * pair.Rstar * (d - d_el))


def unloading_state(pair: Pair, delta_max: float) -> tuple[float, float, float]:
    """(F_max, R_c, delta_p) fixed at the end of an approach to delta_max (eqs 4.15, 4.16).

    Never yielded: R_c = R*, delta_p = 0.
    """
    F_max = float(loading_force(pair, delta_max))
    if delta_max <= elastic_limit_overlap(pair):
        return F_max, pair.Rstar, 0.0
    a = math.sqrt(pair.Rstar * delta_max)
    R_c = 4.0 * pair.Estar * a**3 / (3.0 * F_max)
    delta_p = delta_max - (F_max / hertz_k(pair, R_c)) ** (2.0 / 3.0)
    return F_max, R_c, delta_p


#: a stretched neck acts until its surfaces are this fraction of R_i + R_j apart (model gaebler's
#: Gaebler::NECK_REACH, custom_contact/src/normal_model_gaebler.h)
NECK_REACH = 1.0e-3


def neck_state(pair: Pair, ratio: float, delta_0: float = 0.0) -> dict:
    """A sintered neck of X/D = ``ratio`` in model gaebler (custom_contact/src, header comment).

    The neck is a contact that starts yielded with the contact radius a_n = ratio 2 R* (X/2 for
    equal spheres): the unloading curve of a virgin contact loaded to delta_max = a_n^2 / R*
    (eqs 4.13, 4.15, 4.16), shifted so that it rests (F_cn = F_adh) at the geometric overlap
    ``delta_0`` where it forms. It breaks at the tension F_adh = 1.5 pi R_c Gamma, when the shifted
    overlap falls to delta_p. At rest its contact radius is a_r = sqrt(R_c delta_r) and its normal
    stiffness dF/d(delta) = 2 E* a_r.
    """
    a_n = 2.0 * ratio * pair.Rstar
    delta_max = a_n**2 / pair.Rstar
    F_max, R_c, delta_p = unloading_state(pair, delta_max)
    F_adh = adhesion_force(pair, R_c)
    delta_r = (F_adh / hertz_k(pair, R_c)) ** (2.0 / 3.0)
    a_r = math.sqrt(R_c * delta_r)
    return {
        "a_n": a_n,
        "delta_max": delta_max,
        "F_max": F_max,
        "R_c": R_c,
        "delta_p": delta_p,
        "F_adh": F_adh,
        "delta_r": delta_r,
        "a_rest": a_r,
        "stiffness": 2.0 * pair.Estar * a_r,
        "offset": delta_p + delta_r - delta_0,
        # the geometric overlap at which it breaks
        "delta_break": delta_0 - delta_r,
    }


def adhesion_force(pair: Pair, R_c: float | None = None) -> float:
    """F_adh = (3/2) pi R_c Gamma [N], attractive while overlapping (eqs 4.17, 4.19)."""
    return ADHESION_FACTOR * math.pi * (pair.Rstar if R_c is None else R_c) * pair.Gamma


def loading_work(pair: Pair, delta_max: float) -> float:
    """W_load = integral_0^delta_max of the virgin loading force [J]."""
    d_el = elastic_limit_overlap(pair)
    k = hertz_k(pair)
    if delta_max <= d_el:
        return 0.4 * k * delta_max**2.5
    h = delta_max - d_el
    return 0.4 * k * d_el**2.5 + k * d_el**1.5 * h + 0.5 * math.pi * pair.y * pair.Rstar * h**2


def elastic_energy_at_max(pair: Pair, delta_max: float) -> float:
    """Energy returned by unloading from delta_max: (2/5) k(R_c) (delta_max - delta_p)^(5/2) [J]."""
    _, R_c, delta_p = unloading_state(pair, delta_max)
    return 0.4 * hertz_k(pair, R_c) * (delta_max - delta_p) ** 2.5


def plastic_dissipation(pair: Pair, delta_max: float) -> float:
    """Area of the loading-unloading loop of F_cn to delta_max [J]."""
    return loading_work(pair, delta_max) - elastic_energy_at_max(pair, delta_max)


def energy_history(pair: Pair, delta):
    """Elastic and plastic energy along an overlap history delta(t) [J], for Fig 4.5.

    The elastic energy is what the unloading curve from the running maximum
    overlap returns from the current overlap; the plastic energy is the loop
    area up to the running maximum.
    """
    delta = np.clip(np.asarray(delta, dtype=float), 0.0, None)
    running_max = np.maximum.accumulate(delta)
    elastic = np.zeros_like(delta)
    plastic = np.zeros_like(delta)
    cache: dict[float, tuple] = {}
    for i, (d, dm) in enumerate(zip(delta, running_max)):
        if dm <= 0.0:
            continue
        if dm not in cache:
            _, R_c, d_p = unloading_state(pair, dm)
            cache[dm] = (hertz_k(pair, R_c), d_p, plastic_dissipation(pair, dm))
        k_c, d_p, w_p = cache[dm]
        elastic[i] = 0.4 * k_c * max(d - d_p, 0.0) ** 2.5
        plastic[i] = w_p
    return elastic, plastic


def adhesion_net_loss(pair: Pair, delta_max: float, n: int = 2001) -> float:
    """Net energy taken by adhesion over one approach to delta_max and full separation [J].

    Approach: the attraction F_adh(R_c(delta)) does work int_0^delta_max F_adh d delta,
    with R_c following the running maximum (R* until yield); restitution: it
    takes back F_adh(R_c(delta_max)) delta_max.
    """
    if pair.Gamma == 0.0 or delta_max <= 0.0:
        return 0.0
    grid = np.linspace(0.0, delta_max, n)
    rc = np.array([unloading_state(pair, d)[1] if d > 0 else pair.Rstar for d in grid])
    gained = np.trapezoid(ADHESION_FACTOR * math.pi * rc * pair.Gamma, grid)
    returned = adhesion_force(pair, rc[-1]) * delta_max
    return float(returned - gained)


def hooke_stiffness(pair: Pair, characteristic_velocity: float) -> float:
    """Stock LIGGGHTS hooke's spring [N/m]: k_n = (16/15) sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5),
    the secant stiffness of the Hertz contact at the characteristic velocity V (normal_model_hooke.h)."""
    s = math.sqrt(pair.Rstar)
    return (
        16.0 / 15.0 * s * pair.Estar * (15.0 * pair.mstar * characteristic_velocity**2 / (16.0 * s * pair.Estar)) ** 0.2
    )


def hooke_contact_time(pair: Pair, characteristic_velocity: float, restitution: float) -> float:
    """Contact time of a linear spring-dashpot (thesis Appendix B; stock hooke): the overlap
    delta(t) = (v / w_d) exp(-g t / 2 m*) sin(w_d t) returns to zero at t = pi / w_d, with
    w_d^2 = k_n / m* - (g / 2 m*)^2 and LIGGGHTS's damping g = sqrt(4 m* k_n ln^2 e / (ln^2 e + pi^2)),
    so t_c = sqrt(m* / k_n) sqrt(pi^2 + ln^2 e), whatever the impact speed [s]."""
    k = hooke_stiffness(pair, characteristic_velocity)
    return math.sqrt(pair.mstar / k) * math.sqrt(math.pi**2 + math.log(restitution) ** 2)


def restitution_by_integration(pair: Pair, v: float, rtol: float = 1e-11) -> dict:
    """The thesis law's head-on collision integrated as an ODE, independently of the engine.

    m* d^2 delta/dt^2 = -F(delta), F = F_cn - F_adh (eqs 4.9-4.17): approach on the virgin
    curve (F_adh = (3/2) pi R_c Gamma with R_c = R* until yield and eq 4.16 at the current delta
    after it) until d delta/dt = 0 at delta_max; then the unloading curve of eq 4.15 with R_c and
    delta_p fixed there, until delta = 0. SciPy's adaptive Runge-Kutta (DOP853) with event location,
    tolerance ``rtol``. Returns e = -u_out / v, contact time and delta_max; e = 0 if the bodies stick.
    """
    d_el = elastic_limit_overlap(pair)

    def approach(d):
        d = max(d, 0.0)
        R_c = pair.Rstar if d <= d_el else unloading_state(pair, d)[1]
        return float(loading_force(pair, d)) - adhesion_force(pair, R_c)

    def recede_from(d_max):
        _, R_c, d_p = unloading_state(pair, d_max)
        k_c, F_adh = hertz_k(pair, R_c), adhesion_force(pair, R_c)
        return (lambda d: k_c * max(d - d_p, 0.0) ** 1.5 - F_adh), 0.0

    return _collide(pair, v, approach, recede_from, rtol)


# ---- Thornton (1997) and Thornton & Ning (1998): the references of the thornton_ning law
#      (custom_contact/patches/0005, custom_contact/README.md)


def thornton_1997_restitution(pair: Pair, v: float) -> float:
    """Thornton's (1997) closed-form restitution of elastic-perfectly plastic spheres without
    adhesion (his eq 41), with v_y the speed at which yield starts (here eq 4.20's, the same onset:
    p_0 = y): e = sqrt(6 sqrt(3)/5) sqrt(1 - (v_y/v)^2/6) [r / (r + 2 sqrt(6/5 - r^2/5))]^(1/4),
    r = v_y / v; e = 1 for v <= v_y. The thesis law without adhesion is this model."""
    v_y = limiting_elastic_velocity(pair)
    if v <= v_y:
        return 1.0
    r = v_y / v
    return (
        math.sqrt(6.0 * math.sqrt(3.0) / 5.0)
        * math.sqrt(1.0 - r * r / 6.0)
        * (r / (r + 2.0 * math.sqrt(6.0 / 5.0 - r * r / 5.0))) ** 0.25
    )


def jkr_curve(pair: Pair, a, R=None):
    """The JKR overlap and force at contact radius ``a`` [m] for radius R (default R*): delta =
    a^2/R - sqrt(2 pi Gamma a / E*), F = 4 E* a^3/(3R) - sqrt(8 pi Gamma E* a^3) (Johnson, Kendall
    & Roberts 1971; Thornton & Ning 1998 eqs 1-2)."""
    R = pair.Rstar if R is None else R
    a = np.asarray(a, dtype=float)
    E, G = pair.Estar, pair.Gamma
    return a * a / R - np.sqrt(2.0 * math.pi * G * a / E), 4.0 * E * a**3 / (3.0 * R) - np.sqrt(
        8.0 * math.pi * G * E * a**3
    )


def jkr_separation_work(pair: Pair) -> float:
    """The work [J] that separates an elastic JKR contact under displacement control: the area under
    the attractive force from zero overlap (where the contact forms on approach, at -8/9 F_c) to the
    pull-off (-5/9 F_c, where the curve turns back); the only loss of an elastic adhesive collision.
    By quadrature of :func:`jkr_curve` (Thornton & Ning 1998 round it to 7.09 (Gamma^5 R^4 / E*^2)^(1/3))."""
    from scipy.integrate import quad

    R, E, G = pair.Rstar, pair.Estar, pair.Gamma
    if G == 0.0:
        return 0.0
    c = math.sqrt(2.0 * math.pi * G / E)
    a_pull, a_zero = (c * R / 4.0) ** (2.0 / 3.0), (c * R) ** (2.0 / 3.0)

    def integrand(a):
        force = float(jkr_curve(pair, a)[1])
        return -force * (2.0 * a / R - 0.5 * c / math.sqrt(a))

    return quad(integrand, a_pull, a_zero, epsabs=0.0, epsrel=1e-12)[0]


def sticking_velocity_jkr(pair: Pair) -> float:
    """The highest impact speed [m/s] at which elastic adhesive (JKR) spheres stick: the kinetic
    energy m* v^2 / 2 the separation work takes (Thornton & Ning 1998, eq 23: v_s = 1.84 (Gamma^5 /
    (rho^3 E*^2 R^5))^(1/6) for a sphere on a wall)."""
    return math.sqrt(2.0 * jkr_separation_work(pair) / pair.mstar)


def _tn_constants(pair: Pair) -> dict:
    """thornton_ning's constants of a pair (custom_contact/README.md, patch 0005): c, a_y, delta_y, F_y."""
    R, E, G, py = pair.Rstar, pair.Estar, pair.Gamma, pair.y
    c = math.sqrt(2.0 * math.pi * G / E)
    alpha, beta = 2.0 * E / (math.pi * R), math.sqrt(2.0 * G * E / math.pi)
    a = py / alpha
    for _ in range(200):  # 2 E a / (pi R) - sqrt(2 Gamma E / (pi a)) = p_y, from the Hertzian radius up
        step = (alpha * a - beta / math.sqrt(a) - py) / (alpha + 0.5 * beta / a**1.5) if G else 0.0
        a -= step
        if abs(step) <= 1e-15 * a:
            break
    d_y, F_y = (float(x) for x in jkr_curve(pair, a))
    return {"c": c, "a_y": a, "delta_y": d_y, "F_y": F_y}


def _tn_curve(pair: Pair, delta_max: float) -> tuple[float, float]:
    """The JKR curve (radius R_x, offset d_x) a thornton_ning contact unloads on after ``delta_max``:
    R*, 0 until it yields; R_p and d_p after (custom_contact/README.md, patch 0005)."""
    k = _tn_constants(pair)
    if delta_max <= k["delta_y"]:
        return pair.Rstar, 0.0
    R, E, c = pair.Rstar, pair.Estar, k["c"]
    a_p = math.sqrt(k["a_y"] ** 2 + R * (delta_max - k["delta_y"]))
    F_p = k["F_y"] + math.pi * pair.y * R * (delta_max - k["delta_y"])
    Rx = 4.0 * E * a_p**3 / (3.0 * (F_p + 2.0 * E * c * a_p**1.5))
    return Rx, delta_max - a_p * a_p / Rx + c * math.sqrt(a_p)


def thornton_ning_yield_overlap(pair: Pair) -> float:
    """The overlap [m] at which a thornton_ning contact of ``pair`` starts to yield: where the JKR
    contact's mean pressure reaches the limiting pressure p_y = 1.59 sigma_y (patch 0005)."""
    return _tn_constants(pair)["delta_y"]


def thornton_ning_unloading_offset(pair: Pair, delta_max: float) -> float:
    """The offset [m] of the JKR curve a thornton_ning contact unloads on after a largest overlap
    ``delta_max`` (its permanent overlap: where the curve's Hertzian part vanishes); 0 while it has not
    yielded."""
    return _tn_curve(pair, delta_max)[1]


def _tn_pull_off(pair: Pair, Rx: float) -> float:
    """The overlap, relative to its curve's offset, where a JKR curve of radius Rx turns back."""
    c = _tn_constants(pair)["c"]
    x = (c * Rx / 4.0) ** (1.0 / 3.0)  # x = sqrt(a): d delta / da = 0
    return x**4 / Rx - c * x


def thornton_ning_force(pair: Pair, delta: float, delta_max: float) -> float | None:
    """The normal force [N] of thornton_ning (Thornton & Ning 1998 as patch 0005 writes it) at overlap
    ``delta`` of a contact whose largest overlap so far is ``delta_max``; None past the pull-off of
    its curve (the contact has broken). Independent of the engine: the reference of its tests."""
    from scipy.optimize import brentq

    k = _tn_constants(pair)
    if delta_max > k["delta_y"] and delta >= delta_max:  # the plastic branch
        return k["F_y"] + math.pi * pair.y * pair.Rstar * (delta - k["delta_y"])
    E, c = pair.Estar, k["c"]
    Rx, dx = _tn_curve(pair, delta_max)
    d_rel = delta - dx
    if c == 0.0:
        return 4.0 * E * math.sqrt(Rx) * d_rel**1.5 / 3.0 if d_rel >= 0 else None
    if d_rel < _tn_pull_off(pair, Rx):
        return None
    a_pull = (c * Rx / 4.0) ** (2.0 / 3.0)
    hi = 2.0 * a_pull
    while hi * hi / Rx - c * math.sqrt(hi) < d_rel:
        hi *= 2.0
    f = lambda x: x * x / Rx - c * math.sqrt(x) - d_rel  # noqa: E731
    # at the pull-off itself f(a_pull) = 0 up to rounding, which may give it either sign
    a = a_pull if f(a_pull) >= 0.0 else brentq(f, a_pull, hi, xtol=1e-18, rtol=1e-15)
    return float(jkr_curve(pair, a, Rx)[1])


def _collide(pair: Pair, v: float, approach, recede_from, rtol: float) -> dict:
    """A head-on collision m* d^2 delta/dt^2 = -F as an ODE (SciPy's DOP853 with event location):
    ``approach(delta)`` the force from first contact to the turning point at delta_max, then
    ``recede_from(delta_max)`` -> (force(delta), delta_out): the force on the way out and the overlap
    where the bodies part. Returns e = -u_out / v (0 if they turn back before parting: stuck), the
    contact time and delta_max."""
    from scipy.integrate import solve_ivp

    m, t_scale = pair.mstar, hertz_contact_time(pair, v)
    atol = 1e-14 * t_scale * v
    turn = lambda t, y: y[1]  # noqa: E731
    turn.terminal, turn.direction = True, -1
    a = solve_ivp(
        lambda t, y: [y[1], -approach(y[0]) / m],
        (0.0, 10 * t_scale),
        [0.0, v],
        method="DOP853",
        events=turn,
        rtol=rtol,
        atol=atol,
    )
    d_max, t1 = float(a.y_events[0][0][0]), float(a.t_events[0][0])
    force, d_out = recede_from(d_max)
    out = lambda t, y: y[0] - d_out  # noqa: E731
    out.terminal, out.direction = True, -1
    stop = lambda t, y: y[1]  # noqa: E731 -- turned back by adhesion: stuck
    stop.terminal, stop.direction = True, 1
    b = solve_ivp(
        lambda t, y: [y[1], -force(y[0]) / m],
        (t1, t1 + 50 * t_scale),
        [d_max, 0.0],
        method="DOP853",
        events=[out, stop],
        rtol=rtol,
        atol=atol,
    )
    if len(b.t_events[0]) == 0:
        return {"restitution": 0.0, "contact_time_s": None, "max_overlap_m": d_max}
    return {
        "restitution": float(-b.y_events[0][0][1] / v),
        "contact_time_s": float(b.t_events[0][0]),
        "max_overlap_m": d_max,
    }


def thornton_ning_restitution(pair: Pair, v: float, rtol: float = 1e-10) -> float:
    """A head-on collision under thornton_ning's force (:func:`thornton_ning_force`) integrated as an
    ODE: approach from delta = 0 (the contact forms there, JKR's snap-in), loading to the turning
    point, unloading on the curve of that delta_max through the neck to its pull-off. Returns
    e = -u_out / v; 0 if the bodies stick (they turn back inside the neck)."""

    def recede_from(d_max):
        Rx, dx = _tn_curve(pair, d_max)
        d_out = dx + _tn_pull_off(pair, Rx)
        return (lambda d: thornton_ning_force(pair, max(d, d_out), d_max) or 0.0), d_out

    def approach(d):
        return thornton_ning_force(pair, max(d, 0.0), max(d, 0.0))

    return _collide(pair, v, approach, recede_from, rtol)["restitution"]
