"""The material include of a run: the per-type and per-pair properties LIGGGHTS's contact models read
(``fix property/global``), written from the config's materials, and the stock laws' restitution and
yield ratio. The decks include it as ``materials.in`` (:func:`liggghts_inputs.engine.launch.run_deck` writes
it into the run directory)."""

from __future__ import annotations

import math

from liggghts_inputs.physics.materials import InputError, Material, rolling_on

#: atom types of the single-collision decks: sphere 1, sphere 2, wall
N_TYPES = 3


def _fmt(x: float) -> str:
    return repr(float(x))


def restitution_matrix(restitution, n: int) -> list[list[float]]:
    """A coefficient of restitution per type pair, from one number or an n x n matrix; each in (0, 1]."""
    if isinstance(restitution, (int, float)):
        mat = [[float(restitution)] * n for _ in range(n)]
    else:
        mat = [[float(x) for x in row] for row in restitution]
        if len(mat) != n or any(len(r) != n for r in mat):
            raise InputError(f"restitution: need a {n}x{n} matrix of type pairs")
    for row in mat:
        for e in row:
            if not 0.0 < e <= 1.0:
                raise InputError(f"restitution = {e}: a coefficient of restitution must lie in (0, 1]")
    return mat


#: stock hooke's characteristic velocity [m/s] unless the config says otherwise
#: (config key hooke_characteristic_velocity)
HOOKE_CHARACTERISTIC_VELOCITY = 4.5


def per_pair_line(prop: str, matrix) -> str:
    """The materials include's `fix mat_<prop> ... peratomtypepair n` line of an n x n matrix (a
    deck that redefines one property, e.g. the pour's friction, writes the same line)."""
    n = len(matrix)
    return f"fix mat_{prop} all property/global {prop} peratomtypepair {n} " + " ".join(
        _fmt(matrix[i][j]) for i in range(n) for j in range(n)
    )


def materials_include(
    types: list[Material],
    mu: list[list[float]],
    restitution=1.0,
    characteristic_velocity: float = HOOKE_CHARACTERISTIC_VELOCITY,
    repulsive_friction: bool = False,
) -> str:
    """The `fix property/global` lines for atom types 1..n, for every law the decks can run.

    Per type: youngsModulus, poissonsRatio, yieldStress, surfaceFreeEnergy (the thesis law mixes
    them: E*, min sigma_y, Gamma = 2 sqrt(gamma_i gamma_j); thornton_ning reads yieldStress too,
    custom_contact/patches/0005). Per type pair: coefficientFriction ``mu``,
    coefficientRestitution (stock laws: one number or a matrix) and surfaceEnergy = Gamma
    (thornton_ning's pull-off 1.5 pi R* gamma_s is then the thesis's). Scalar:
    characteristicVelocity (stock hooke's stiffness) [m/s]; repulsiveFriction (the thesis law's
    Coulomb limit on the net normal force of eq 4.18, 0, or on its repulsive part alone, 1). With a
    material's rolling friction mu_r > 0: coefficientRollingFriction per pair (the smaller mu_r) and
    the deck variable ``rolling`` = 1 (laws/gaebler.in adds LIGGGHTS's epsd2 rolling model).
    """
    n = len(types)
    e = restitution_matrix(restitution, n)
    lines = [f"# material properties of atom types 1..{n}: " + ", ".join(m.name for m in types)]

    def per_type(prop: str, values):
        lines.append(f"fix mat_{prop} all property/global {prop} peratomtype " + " ".join(_fmt(v) for v in values))

    def per_pair(prop: str, matrix):
        lines.append(per_pair_line(prop, matrix))

    per_type("youngsModulus", [m.E for m in types])
    per_type("poissonsRatio", [m.nu for m in types])
    per_type("yieldStress", [m.sigma_y for m in types])
    per_type("surfaceFreeEnergy", [m.gamma for m in types])
    per_pair("coefficientFriction", mu)
    per_pair("coefficientRestitution", e)
    per_pair("surfaceEnergy", [[2.0 * math.sqrt(a.gamma * b.gamma) for b in types] for a in types])
    if rolling_on(types):
        # LIGGGHTS's epsd2 rolling resistance beside the thesis law (laws/gaebler.in reads `rolling`):
        # the pair's coefficient is the smaller of the two, as the friction coefficient's
        per_pair("coefficientRollingFriction", [[min(a.mu_r, b.mu_r) for b in types] for a in types])
        lines.append("variable rolling index 1")
    lines.append(
        f"fix mat_characteristicVelocity all property/global characteristicVelocity scalar "
        f"{_fmt(characteristic_velocity)}"
    )
    lines.append(
        f"fix mat_repulsiveFriction all property/global repulsiveFriction scalar {int(bool(repulsive_friction))}"
    )
    return "\n".join(lines) + "\n"
