"""Contacts that part and meet again: a collision is a collision, whatever the neighbour list did.

The thesis fixes R_c and delta_p per collision, "at the end of the approach phase" (§4.1.1), so
a contact that has ended leaves nothing behind: the next contact of the same pair starts on the
virgin loading curve. Walls have always cleared their history when a particle is off them;
particle pairs now do too (custom_contact/patches/0004, `gaebler`'s surfacesClose).

The set-up: a 5 mm nylon sphere hits a frozen 5 mm nylon sphere at 3 m/s and yields;
a constant force of 0.94 N pushes it back, so it returns within 0.3 mm and hits again at
about 2.5 m/s, well inside one neighbour-list interval (skin 1 mm).
"""

from __future__ import annotations

import numpy as np
import pytest

from liggghts_inputs.engine.includes import materials_include
from liggghts_inputs.engine.launch import run_deck
from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair
from postprocess.dump import dump_file, read_dump
from postprocess.impact import contact_intervals

V = 3.0  # first impact speed [m/s]
PUSH = 0.94  # constant force towards the target [N]
DT = 1.0e-7  # time step [s]: 1/200 of the nylon-nylon Hertz contact time at 3 m/s
TEND = 6.0e-4  # two bounces and the flight after the second [s]


def _nylon_perspex(settings):
    return settings.material("nylon"), settings.material("perspex")


def _includes(types, mu: float) -> dict:
    return {"materials.in": materials_include(types, [[mu] * 3 for _ in range(3)])}


def _sphere_sphere(
    tmp_path, name, settings, *, neigh_every=0, v=V, gap=1e-6, d1=None, rho1=None, d2=None, target="nylon"
):
    """Sphere 1 (nylon unless d1/rho1 say otherwise) pushed onto a frozen sphere 2 of ``target``."""
    nylon, perspex = _nylon_perspex(settings)
    tgt = nylon if target == "nylon" else perspex
    var = {
        "law": "gaebler",
        "materials": "{run}/materials.in",
        "d1": repr(d1 or nylon.d),
        "rho1": repr(rho1 or nylon.rho),
        "d2": repr(d2 or nylon.d),
        "rho2": repr(tgt.rho),
        "v": repr(v),
        "dt": repr(DT),
        "tend": repr(TEND),
        "gap": repr(gap),
        "push": repr(PUSH),
        "frozen2": 1,
        "type2": 2,
        "neigh_every": neigh_every,
    }
    out = run_deck("in.two_spheres", var, _includes([nylon, tgt, perspex], nylon.mu), tmp_path / name)
    return read_dump(dump_file(out, "dump.collision"))


def _sphere_wall(tmp_path, name, settings):
    nylon, perspex = _nylon_perspex(settings)
    var = {
        "law": "gaebler",
        "materials": "{run}/materials.in",
        "d1": repr(nylon.d),
        "rho1": repr(nylon.rho),
        "v": repr(V),
        "dt": repr(DT),
        "tend": repr(TEND),
        "gap": repr(1e-6),
        "push": repr(PUSH),
    }
    out = run_deck("in.sphere_wall", var, _includes([nylon, nylon, perspex], nylon.mu), tmp_path / name)
    return read_dump(dump_file(out, "dump.collision"))


def _episodes(gap):
    """(first, last) frame of every contact episode (gap < 0), from the project's contact_intervals."""
    frames = np.arange(len(gap))
    return [(int(a), int(b) - 1) for a, b in contact_intervals(frames, gap < 0)]


@pytest.fixture(scope="module")
def recontact(settings, engine, tmp_path_factory):
    """The re-contact run with LIGGGHTS's default neighbour list and with a rebuild every step."""
    tmp = tmp_path_factory.mktemp("recontact")
    return (_sphere_sphere(tmp, "default", settings), _sphere_sphere(tmp, "every_step", settings, neigh_every=1))


def test_recontact_happens_inside_one_neighbour_interval(engine, recontact, settings):
    """The set-up tests what it says: two contact episodes, the first yields (delta_max > delta_el),
    and the sphere never moves half the 1 mm skin away, so the default list is never rebuilt."""
    default, _ = recontact
    nylon = settings.material("nylon")
    gap = -default["x"][:, 0] - nylon.d
    episodes = _episodes(gap)
    assert len(episodes) == 2
    pair = Pair(nylon, nylon)
    assert -gap[episodes[0][0] : episodes[0][1] + 1].min() > 2 * theory.elastic_limit_overlap(pair)
    assert gap.max() < 0.5e-3  # below half the skin, 0.1 (d1 + d2) = 1 mm


def test_recontact_does_not_depend_on_the_neighbour_list(engine, recontact):
    """Default neighbour settings and a rebuild every step give the same trajectory (1e-12 relative):
    the law's state no longer depends on when LIGGGHTS happens to rebuild its list."""
    default, every = recontact
    for col in ("x", "vx", "fx"):
        a, b = default[col][:, 0], every[col][:, 0]
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * np.abs(b).max()), col


def test_second_collision_equals_a_first_collision(engine, recontact, settings, tmp_path):
    """The second collision is a new collision: started afresh from the state just before it
    touches (same gap, same speed, same push), a first collision gives the same rebound speed and
    maximal force (1e-9 relative). On the old curve (stale delta_p, R_c) it left at 2.56 m/s
    instead of 2.25 m/s, 14 % faster."""
    default, _ = recontact
    nylon = settings.material("nylon")
    gap = -default["x"][:, 0] - nylon.d
    (_, end1), (start2, end2) = _episodes(gap)
    k = start2 - 1  # last step before the second touch
    v_in = float(default["vx"][k, 0])
    fresh = _sphere_sphere(tmp_path, "fresh", settings, v=v_in, gap=float(gap[k]))
    gap_f = -fresh["x"][:, 0] - nylon.d
    (s_f, e_f), *_ = _episodes(gap_f)
    n = end2 - start2
    assert e_f - s_f == n
    v_out, v_out_f = default["vx"][end2 + 1, 0], fresh["vx"][e_f + 1, 0]
    assert v_out_f == pytest.approx(v_out, rel=1e-9)
    assert np.abs(fresh["fx"][s_f : e_f + 1, 0]).max() == pytest.approx(
        np.abs(default["fx"][start2 : end2 + 1, 0]).max(), rel=1e-9
    )
    assert v_out < 0 < v_in


def test_wall_recontact_equals_a_particle_of_the_walls_effective_body(engine, settings, tmp_path):
    """A wall is a body with R* = R_1, m* = m_1 and its own material (eqs 4.6, 2.3). A sphere of
    radius 2R and the same mass, pushed onto a frozen perspex sphere of radius 2R, has the same
    R* = R, m* = m_1, E*, y and Gamma, so its two bounces must equal the sphere's on the perspex
    wall: overlap history and velocities agree to 1e-9 relative, through both contacts."""
    nylon, perspex = _nylon_perspex(settings)
    wall = _sphere_wall(tmp_path, "wall", settings)
    big = _sphere_sphere(
        tmp_path, "particle", settings, d1=2 * nylon.d, rho1=nylon.rho / 8, d2=2 * nylon.d, target="perspex"
    )
    gap_w = wall["z"][:, 0] - nylon.radius
    gap_p = -big["x"][:, 0] - 2 * nylon.d
    assert len(_episodes(gap_w)) == 2 and len(_episodes(gap_p)) == 2
    scale = np.abs(gap_w).max()
    assert np.allclose(gap_w, gap_p, rtol=0, atol=1e-9 * scale)
    assert np.allclose(-wall["vz"][:, 0], big["vx"][:, 0], rtol=0, atol=1e-9 * V)
