"""The fouling study's thresholds located by bisection (postprocess/fouling_edges.py), on synthetic
ensembles whose phenomena switch at known speeds: the bisection must bracket the true edge, narrow it
to the configured width in the predicted number of steps, and say why where the map brackets nothing."""

import json
import math

import pandas as pd
import pytest

from postprocess import fouling as fe_pictures
from postprocess import fouling_edges as fe

SPEEDS = [0.05, 0.0889, 0.158, 0.281, 0.5, 0.889, 1.58, 2.81, 5.0]  # the main map's grid
N = 20


def ensemble(v: float, removal_from: float, bounce: tuple[float, float], batch: str = "b2") -> pd.DataFrame:
    """N members at v: every member removes a particle at and above removal_from; below it, every
    member bounces inside the bounce window [lo, hi] and sticks outside it."""
    removed = 1 if v >= removal_from else 0
    incident = "bounce" if (bounce[0] <= v <= bounce[1] and not removed) else "stick"
    m = 1e-10
    return pd.DataFrame(
        {
            "batch": batch,
            "member": range(1, N + 1),
            "v_mps": v,
            "removed": removed,
            "incident": incident,
            "incident_kinetic_energy_J": 0.5 * m * v * v,
        }
    )


def locate(kind: str, removal_from: float, bounce: tuple[float, float], width: float = 0.1) -> dict:
    outcomes = pd.concat([ensemble(v, removal_from, bounce) for v in SPEEDS])
    state = fe.start(outcomes, "b2", kind, width)
    for _ in range(fe.steps_needed(SPEEDS, width)):
        v = state["next_mps"]
        state = fe.step(state, ensemble(v, removal_from, bounce) if v is not None else None)
    return state


@pytest.mark.parametrize(
    "kind,true_edge",
    [("removal_onset", 0.61), ("bounce_low", 0.2), ("bounce_high", 0.43), ("bounce_high", 0.29)],
)
@pytest.mark.parametrize("width", [0.1, 0.25])
def test_the_bisection_brackets_the_true_edge_within_the_width(kind, true_edge, width):
    """A step function of the phenomenon at a known speed: after steps_needed(grid, width) bisections
    (2 for the main map's factor-1.78 grid at 10 %) the bracket holds the true edge and lies within
    ``width`` of its geometric middle, which is the located edge; the energy is a mean incident's there."""
    removal_from, bounce = (true_edge, (0.1, 0.45)) if kind == "removal_onset" else (3.0, (0.1, 0.45))
    if kind == "bounce_low":
        bounce = (true_edge, 0.45)
    elif kind == "bounce_high":
        bounce = (0.1, true_edge)
    s = locate(kind, removal_from, bounce, width)
    assert s["located"], s["not_located"]
    lo, hi = s["lo_mps"], s["hi_mps"]
    # a lower edge: not seen at lo, seen at hi (the edge in (lo, hi]); a higher edge: seen at lo, not at hi
    assert lo < true_edge <= hi if kind != "bounce_high" else lo <= true_edge < hi
    assert hi / lo <= (1 + width) / (1 - width)
    assert s["edge_mps"] == pytest.approx(math.sqrt(lo * hi))
    assert abs(s["edge_mps"] / true_edge - 1) <= width
    seen = {r["v_mps"]: r["seen"] for r in s["tried"]}
    assert seen[lo] != seen[hi]
    assert len(s["tried"]) >= len(SPEEDS)  # the map's speeds, then one ensemble per bisection that ran
    row = fe.table({"main": [s]}).iloc[0]
    assert row["kinetic_energy_J"] == pytest.approx(0.5 * 1e-10 * s["edge_mps"] ** 2)


def test_steps_needed_follow_the_grid():
    """Bisection k halves log(hi/lo): a factor 1.78 needs 2 halvings to reach (1.1/0.9) = 1.22, a
    factor 10 needs 4 (10^(1/16) = 1.155), a grid already fine enough none, one speed none."""
    assert fe.steps_needed(SPEEDS, 0.1) == 2
    assert fe.steps_needed([0.1, 1.0], 0.1) == 4
    assert fe.steps_needed([1.0, 1.1], 0.1) == 0
    assert fe.steps_needed([1.0], 0.1) == 0


def test_an_edge_the_map_does_not_bracket_is_not_located_and_says_why():
    never = locate("bounce_low", 3.0, (10.0, 20.0))
    assert not never["located"] and "not seen at any speed of the map" in never["not_located"]
    below = locate("removal_onset", 0.01, (0.1, 0.2))
    assert not below["located"] and "lowest speed, 0.05 m/s" in below["not_located"]
    above = locate("bounce_high", 30.0, (0.01, 9.0))
    assert not above["located"] and "highest speed, 5 m/s" in above["not_located"]
    assert len(never["tried"]) == len(below["tried"]) == len(above["tried"]) == len(SPEEDS)  # nothing run


def test_the_probabilities_carry_their_95_percent_intervals():
    """Each tried speed: k of n with the Wilson interval (0 of 20: 0-0.16; 20 of 20: 0.84-1)."""
    s = locate("removal_onset", 0.61, (0.1, 0.45))
    by_v = {r["v_mps"]: r for r in s["tried"]}
    assert by_v[0.05]["k"] == 0 and by_v[0.05]["p_hi"] == pytest.approx(0.161, abs=1e-3)
    assert by_v[5.0]["k"] == N and by_v[5.0]["p_lo"] == pytest.approx(0.839, abs=1e-3)


def test_every_edge_of_a_variant_moves_in_one_step_as_the_workflow_runs_it(tmp_path):
    """The workflow's checkpoint (rules/fouling.smk): begin() brackets every edge of a variant on its
    map, each later step runs the ensembles next_speeds() asks for (once per batch and speed) and
    advance() halves every bracket at once; read_table() gives the rows in the edges' order. The
    edges must come out as the one-edge bisection of :func:`locate` finds them, in both batches."""
    edges_true = {"b1": (0.61, (0.2, 0.43)), "b2": (1.2, (0.12, 0.3))}
    keys = [f"{b}/{k}" for b in edges_true for k in ("removal_onset", "bounce_low", "bounce_high")]

    def run(batch, v):
        removal_from, bounce = edges_true[batch]
        return ensemble(v, removal_from, bounce, batch=batch)

    outcomes = pd.concat([run(b, v) for b in edges_true for v in SPEEDS])
    edges = fe.begin(outcomes, keys, 0.1)
    for _ in range(fe.steps_needed(SPEEDS, 0.1)):
        speeds = fe.next_speeds(edges)
        assert len(speeds) == len(set(speeds))
        ensembles = pd.concat([run(b, v) for b, v in speeds]) if speeds else None
        edges = fe.advance(edges, ensembles)
    for key, s in edges.items():
        batch, kind = key.split("/")
        removal_from, bounce = edges_true[batch]
        true = {"removal_onset": removal_from, "bounce_low": bounce[0], "bounce_high": bounce[1]}[kind]
        assert s["located"] and abs(s["edge_mps"] / true - 1) <= 0.1, (key, s)
    path = tmp_path / "step2.json"
    path.write_text(json.dumps({"edges": dict(sorted(edges.items()))}))
    table = fe.read_table({"main": path}, {"main": keys})
    assert list(table["batch"] + "/" + table["edge"]) == keys
    assert "located at" in fe.describe(edges)


def test_the_pictures_show_the_impact_the_docs_say():
    """The bounce picture: the speed with the most bounces (the lowest of equal counts), its first
    member that bounced; the removal picture: the highest speed with a removal, its first remover."""
    rows = [
        (0.2, 1, "stick", 0),
        (0.2, 2, "bounce", 0),
        (0.3, 1, "bounce", 0),
        (0.3, 2, "stick", 0),
        (0.4, 3, "bounce", 0),
        (0.4, 2, "bounce", 1),
        (0.5, 2, "stick", 1),
        (0.5, 1, "stick", 0),
    ]
    df = pd.DataFrame(rows, columns=["v_mps", "member", "incident", "removed"]).assign(batch="b1")
    assert fe_pictures.choose_bounce(df, "b1") == (0.4, 2)
    assert fe_pictures.choose_removal(df, "b1") == (0.5, 2)
    assert fe_pictures.choose_bounce(df, "b2") is None
    assert fe_pictures.choose_removal(df[df["removed"] == 0], "b1") is None


def test_the_bounce_counts_follow_the_threshold_the_classification_reads(tmp_path):
    """postprocess.fouling.bounce_sensitivity: an incident off the bed bounces at a threshold h
    (bed diameters) if its cluster can rise ballistically at least h d, and under the camera-like
    criterion if it can rise one pixel of the experiment's camera (1/64 mm); one in the bed, or
    moving down, never. Hand-made summaries of known rises."""
    d = 29e-6
    cases = [(False, 0.3 * d), (False, 0.8 * d), (False, 1.5 * d), (False, 3.0 * d), (True, 5.0 * d), (False, None)]
    paths = []
    for k, (in_bed, rise) in enumerate(cases, start=1):
        p = tmp_path / f"k{k}.json"
        p.write_text(
            json.dumps({"batch": "b1", "v_mps": 0.5, "member": k, "incident_in_bed": in_bed, "incident_rise_m": rise})
        )
        paths.append(p)
    row = fe_pictures.bounce_sensitivity(paths, d).iloc[0]
    assert row["n"] == 6
    assert [row[f"bounces_rise{h:g}"] for h in (0.25, 0.5, 1, 2)] == [4, 3, 2, 1]
    # one pixel, 15.6 um = 0.54 d: the rises of 0.8, 1.5 and 3 d
    assert row["bounces_camera"] == 3
    assert 0 <= row["p_rise1_lo"] <= 2 / 6 <= row["p_rise1_hi"] <= 1
