"""The deposition kernel (postprocess/kernel.py) on impacts whose answer is known by hand: the
table's probabilities and masses, the closed forms recovering the law that made the data, the
interpolation between the map's batches and speeds, and the expectation over a flow."""

import math

import numpy as np
import pandas as pd
import pytest

from postprocess import kernel
from postprocess.fouling import wilson

RHO = 8960.0


def mass(d):
    return RHO * math.pi / 6 * d**3


def impacts(rows):
    """rows: (batch, v, d, stays, removed, removed mass) -> the map's impact table."""
    out = []
    for k, (b, v, d, stays, n_rem, m_rem) in enumerate(rows, start=1):
        inc = "stick" if stays else "bounce"
        out.append(
            {
                "batch": b,
                "member": k,
                "v_mps": v,
                "incident_diameter_m": d,
                "incident_mass_kg": mass(d),
                "incident_kinetic_energy_J": 0.5 * mass(d) * v**2,
                "incident": inc,
                "outcome": inc + ("+removal" if n_rem else ""),
                "removed": n_rem,
                "removed_mass_kg": m_rem,
            }
        )
    return pd.DataFrame(out)


def test_the_table_counts_what_stays_and_what_leaves():
    """At one speed, 10 impacts of 50 um: 7 incidents stay, 3 of those remove 2 particles of 29 um
    each; the 3 that leave remove nothing. P(stick) = 0.7 with Wilson's interval, the mean removed
    number 0.6 and mass 0.6 m_29, the net deposited mass per impact (7 m_50 - 6 m_29) / 10."""
    d, m29 = 50e-6, mass(29e-6)
    rows = [("b2", 0.5, d, True, 2, 2 * m29)] * 3 + [("b2", 0.5, d, True, 0, 0.0)] * 4
    rows += [("b2", 0.5, d, False, 0, 0.0)] * 3
    t = kernel.kernel_table(impacts(rows)).iloc[0]
    assert t["p_stick"] == pytest.approx(0.7) and t["p_bounce"] == pytest.approx(0.3)
    assert (t["p_stick_lo"], t["p_stick_hi"]) == pytest.approx(wilson(7, 10))
    assert t["p_removal"] == pytest.approx(0.3)
    assert t["mean_removed"] == pytest.approx(0.6)
    assert t["mean_removed_mass_kg"] == pytest.approx(0.6 * m29, rel=1e-12)
    assert t["mean_net_deposited_mass_kg"] == pytest.approx((7 * mass(d) - 6 * m29) / 10, rel=1e-12)
    assert t["mean_net_deposited_mass_lo_kg"] <= t["mean_net_deposited_mass_kg"] <= t["mean_net_deposited_mass_hi_kg"]
    assert t["net_deposited_fraction"] == pytest.approx(t["mean_net_deposited_mass_kg"] / mass(d))


def test_the_closed_forms_recover_the_law_that_made_the_impacts():
    """Impacts drawn from P(stick) = 1 / (1 + exp((ln v - ln 0.5) / 0.3)), 400 a speed, and removing
    m = 2e-3 (E - 1e-11)^1.2 kg above E_0 = 1e-11 J: the maximum-likelihood logistic returns v_c to
    5 % and w to 15 % (the binomial noise of 400 draws), its interval holds them; the power law's
    exponent to 5 %."""
    rng = np.random.default_rng(3)
    d = 50e-6
    rows = []
    for v in np.geomspace(0.1, 3.0, 12):
        p = 1 / (1 + math.exp((math.log(v) - math.log(0.5)) / 0.3))
        e = 0.5 * mass(d) * v**2
        m_rem = 2e-3 * (e - 1e-11) ** 1.2 if e > 1e-11 else 0.0
        rows += [("b2", float(v), d, bool(rng.random() < p), int(m_rem > 0), m_rem) for _ in range(400)]
    fit = kernel.fit_kernel(impacts(rows), gamma=0.027, n_boot=20)
    s = fit["batches"]["b2"]["sticking"]
    assert s["v_c_mps"] == pytest.approx(0.5, rel=0.05) and s["width_ln_v"] == pytest.approx(0.3, rel=0.15)
    assert not s["at_bound"]
    iv = fit["intervals"]["batches/b2/sticking/v_c_mps"]
    assert iv["lo"] < 0.5 < iv["hi"]
    r = fit["batches"]["b2"]["removal"]
    assert r["exponent"] == pytest.approx(1.2, rel=0.05)


def test_a_map_without_a_transition_has_no_logistic_and_says_so():
    """Every incident stays: no logistic at all. Four in five stay at both of two speeds: the half
    point lies beyond the speeds, and the fit says it stopped at its bound."""
    rows = [("b1", v, 29e-6, True, 0, 0.0) for v in (0.1, 0.5, 1.0) for _ in range(5)]
    fit = kernel.fit_kernel(impacts(rows), gamma=0.027, n_boot=5)
    assert fit["batches"]["b1"]["sticking"] is None and fit["collapse"]["pooled"] is None
    rows = [("b1", v, 29e-6, k < 16, 0, 0.0) for v in (0.5, 0.889) for k in range(20)]
    fit = kernel.fit_kernel(impacts(rows), gamma=0.027, n_boot=5)
    assert fit["batches"]["b1"]["sticking"]["at_bound"]


def test_the_kernel_between_the_maps_points_is_linear_in_ln_d_and_ln_v():
    """Two batches (30 and 60 um) at 0.25 and 1 m/s with P(stick) 1, 0.5 (30 um) and 0.5, 0 (60 um):
    at the points themselves the table's values; at 0.5 m/s (midway in ln v) and 42.4 um (midway in
    ln d) the mean of the four, 0.5; the net deposited mass scales with the incident's own mass."""
    rows = []
    for b, d, ps in (("b1", 30e-6, (1.0, 0.5)), ("b2", 60e-6, (0.5, 0.0))):
        for v, p in zip((0.25, 1.0), ps, strict=True):
            rows += [(b, v, d, k < 20 * p, 0, 0.0) for k in range(20)]
    df = impacts(rows)
    table = kernel.kernel_table(df)
    e = kernel.evaluate(table, [], [30e-6, 60e-6, math.sqrt(30e-6 * 60e-6)], [0.25, 1.0, 0.5], RHO)
    assert e["p_stick"] == pytest.approx([1.0, 0.0, 0.5])
    assert e["net_deposited_mass_kg"][2] == pytest.approx(0.5 * mass(math.sqrt(30e-6 * 60e-6)), rel=1e-9)
    assert e["inside"].all()
    out = kernel.evaluate(table, [], 100e-6, 3.0, RHO)
    assert not out["inside"][0] and out["p_stick"][0] == pytest.approx(0.0)  # held at the corner


def test_a_flow_is_the_kernel_averaged_over_its_draws():
    """A flow of one size and two speeds, half each: its P(stick) is the mean of the kernel at the two,
    and its net deposited share of the arriving mass that P(stick) (nothing is removed)."""
    rows = [("b1", v, 30e-6, k < 20 * p, 0, 0.0) for v, p in ((0.25, 0.9), (1.0, 0.3)) for k in range(20)]
    df = impacts(rows)
    table = kernel.kernel_table(df)
    reps = kernel.replicates(df, n_boot=20)
    f = kernel.flow(table, reps, {"samples": [0.25, 1.0]}, {"samples": [30e-6]}, RHO, n=4000)
    assert f["p_stick"] == pytest.approx(0.6, abs=0.02)  # 4000 draws of two speeds: 0.6 +- 0.3/sqrt(4000)*2
    assert f["net_deposited_fraction"] == pytest.approx(f["p_stick"], rel=1e-9)
    assert f["net_deposited_fraction_lo"] <= f["net_deposited_fraction"] <= f["net_deposited_fraction_hi"]
    assert f["outside_map"] == 0.0


def test_the_distributions_have_their_mean_and_spread_and_bad_ones_are_refused():
    rng = np.random.default_rng(4)
    x = kernel.draw({"lognormal": {"mean": 0.7, "sd": 0.3}}, 200000, rng)
    assert x.mean() == pytest.approx(0.7, rel=0.01) and x.std() == pytest.approx(0.3, rel=0.02)
    y = kernel.draw({"normal": {"mean": 40e-6, "sd": 5e-6}}, 200000, rng)
    assert y.min() > 0 and y.mean() == pytest.approx(40e-6, rel=0.01)
    with pytest.raises(ValueError, match="unknown distribution 'uniform'"):
        kernel.draw({"uniform": {"mean": 1, "sd": 1}}, 10, rng)
    with pytest.raises(ValueError, match="mean -1.0 > 0"):
        kernel.draw({"lognormal": {"mean": -1, "sd": 1}}, 10, rng)


def test_the_command_reads_a_maps_kernel_at_a_point_and_over_a_flow(tmp_path, capsys):
    """tools/kernel.py on a map written by hand: at one of its points the table's P(stick) and net
    deposited mass; over a flow of that point alone the same; without the map, a message naming the
    command that makes it."""
    import json

    from tools import kernel as command

    rows = [("b2", v, 52e-6, k < 10 * p, 0, 0.0) for v, p in ((0.3, 0.8), (0.9, 0.2)) for k in range(10)]
    out = tmp_path / "results" / "fouling" / "main"
    out.mkdir(parents=True)
    impacts(rows).to_csv(out / "outcomes.csv", index=False)
    fast = ["--bootstrap", "20", "--root"]  # (the intervals' resamples: 20 are enough to read the estimates)
    assert command.main(["main", "--d", "52e-6", "--v", "0.3", *fast, str(tmp_path)]) == 0
    got = json.loads(capsys.readouterr().out)
    assert got["p_stick"] == pytest.approx(0.8) and got["inside"]
    assert got["net_deposited_mass_kg"] == pytest.approx(0.8 * mass(52e-6), rel=1e-9)
    flow = ["--speeds", "samples:0.3", "--sizes", "samples:52e-6"]
    assert command.main(["main", *flow, *fast, str(tmp_path)]) == 0
    assert json.loads(capsys.readouterr().out)["p_stick"] == pytest.approx(0.8)
    assert command.main(["main", "--d", "52e-6", "--v", "0.3", *fast, str(tmp_path / "none")]) == 1
    assert "tools/run.py results/fouling/main/outcomes.csv" in capsys.readouterr().err
