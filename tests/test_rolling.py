"""Rolling resistance: a material's mu_r > 0 runs LIGGGHTS's epsd2 rolling model beside the thesis
law (custom_contact/style_contact_model.whitelist), real engine runs."""

import dataclasses

import numpy as np
import pytest
from helpers import dump, run

from liggghts_inputs.beds import Bed
from liggghts_inputs.physics.materials import InputError, Pair
from liggghts_inputs.runs.collision import Collision, history_values
from liggghts_inputs.runs.impact import GRAVITY, Settling
from postprocess.dump import read_dump

W0 = 10.0  # initial spin [rad/s]
T_END = 5.0e-3  # [s]: the rolling torque stops this sphere after ~10 ms at mu_r = 0.1


def _resting_spinner(settings, mu_r: float) -> Collision:
    """A 5 mm steel sphere resting on a steel plate under gravity, spinning about y at W0: no friction
    (mu = 0: the tangential force is zero, only the rolling torque acts on the spin) and no adhesion
    (gamma = 0), started at the Hertz overlap that carries its weight, (m g / k)^(2/3)."""
    steel = dataclasses.replace(settings.materials["steel"], mu=0.0, gamma=0.0, mu_r=mu_r)
    plate = dataclasses.replace(steel, name="plate", d=None)
    pair = Pair(steel, plate, wall=True)
    k = 4.0 / 3.0 * pair.Estar * np.sqrt(pair.Rstar)
    overlap = (steel.mass * GRAVITY / k) ** (2.0 / 3.0)
    return Collision(
        "gaebler",
        pair,
        v=0.0,
        spin=True,
        tangential="history",
        gravity=GRAVITY,
        gap=-overlap,
        tend=T_END,
        dt_override=1.0e-6,
        wy=W0,
    )


def _spin(tmp_path, col, name):
    run(col, tmp_path / name)
    tr = read_dump(dump(tmp_path / name, "dump.collision"))
    return tr.steps * col.dt, tr["omegay"][:, 0]


@pytest.mark.parametrize("mu_r", [0.05, 0.1])
def test_a_spinning_sphere_on_a_plate_slows_at_the_rolling_torque_limit(settings, engine, tmp_path, mu_r):
    """epsd2's torque grows by its spring k_r = k_t R^2 (k_t the law's 8 G* a, here ~1e6 N/m) and is
    limited to mu_r R |F_n|: at 10 rad/s it reaches the limit within a microsecond, and the normal force of
    a sphere resting on the plate is its weight m g. So the spin falls linearly,
    dw/dt = -mu_r R m g / I = -2.5 mu_r g / R (I = 2/5 m R^2): w(t) = w0 - 2.5 mu_r g t / R, checked
    over 5 ms to 1e-4 of the drop at every dumped step (started at the overlap that carries the weight,
    the normal force is m g throughout: measured, the two agree to 1e-11)."""
    col = _resting_spinner(settings, mu_r)
    t, w = _spin(tmp_path, col, "roll")
    theory = W0 - 2.5 * mu_r * GRAVITY / col.pair.a.radius * t
    assert theory[-1] > 0.2 * W0, "the test must end before the sphere stops"
    assert np.max(np.abs(w - theory)) < 1e-4 * (W0 - theory[-1])


def test_without_rolling_friction_the_spin_is_kept(settings, engine, tmp_path):
    """The same sphere with mu_r = 0 (no rolling model: the law's sticking friction alone, mu = 0): no
    torque acts on it, so it keeps w0 to 1e-9."""
    t, w = _spin(tmp_path, _resting_spinner(settings, 0.0), "free")
    assert np.max(np.abs(w - W0)) < 1e-9 * W0


def test_rolling_friction_needs_the_thesis_law_sticking_friction_and_spin(settings):
    """mu_r > 0 where it cannot act is refused before any run, naming the material and what is missing."""
    col = _resting_spinner(settings, 0.1)
    with pytest.raises(InputError, match="needs spin"):
        dataclasses.replace(col, spin=False, wy=0.0)
    with pytest.raises(InputError, match="needs tangential: history"):
        dataclasses.replace(col, tangential="kinetic_coulomb")
    with pytest.raises(InputError, match="thesis law"):
        dataclasses.replace(col, law="hertz", tangential="history")
    nylon = dataclasses.replace(settings.materials["nylon"], mu_r=0.1)
    bed = Bed(nylon, settings.materials["perspex"], layers=2, width=4)
    with pytest.raises(InputError, match=r"bed .*rolling friction \(mu_r > 0 of nylon\) needs spin"):
        Settling("gaebler", bed, settings.materials["steel"], tangential="history")
    with pytest.raises(InputError, match="rolling friction coefficient must be >= 0"):
        dataclasses.replace(nylon, mu_r=-0.1)
    # the epsd2 model's three torque values follow the law's and the sticking friction's in the history
    assert history_values("gaebler", "history", rolling=True) == 10
