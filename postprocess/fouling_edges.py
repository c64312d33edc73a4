"""The fouling study's thresholds located, not read off the speed grid: each batch's removal onset
and the two edges of its bounce window, narrowed by bisection with a full ensemble at every new speed.

An edge is where a phenomenon starts or stops being seen, in the sense the experiment states its
ranges (thesis 3.1.3, Figs 3.7 and 3.8; Table 3.1 for the onset of removal): the lowest (``removal_onset``,
``bounce_low``) or the highest (``bounce_high``) impact speed at which any impact of the ensemble
showed it. *Removal*: any bed particle leaves (whatever the incident does), as the regime map counts
it (:func:`postprocess.fouling.regimes`); *bounce*: the incident leaves the bed, whether it removes
particles or not (the map's "bounce" counts only bounces without removal; the bounce window is where
the incident comes back at all, the experiment's question).

Step 0 brackets the edge between two neighbouring speeds of the variant's map, one where the
phenomenon was seen and one where it was not. Each later step runs the ensemble (every member, the
same incidents and aim points as on the map) at the bracket's geometric middle, rounded to three
significant digits, and keeps the half on whose ends the phenomenon is seen and not seen. The steps
stop once the bracket's ends lie within ``width`` of its middle (hi / lo <= (1 + w) / (1 - w): +-10 %
by default); the edge is the bracket's geometric middle. Each speed tried keeps its count and the
95 % Wilson interval of the probability. An edge is not located (``not_located`` says why) when the map
never saw the phenomenon, or saw it at the map's lowest (highest) speed, where the grid brackets
nothing. A probability that is not monotonic in speed may put a noisy ensemble on the wrong side: the
tried speeds' counts show it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd

# the plan's edge kinds and the steps a bisection needs, named here for the analysis
from liggghts_inputs.studies.fouling import EDGE_KINDS as KINDS
from liggghts_inputs.studies.fouling import edge_steps as steps_needed  # noqa: F401

from .fouling import EXPERIMENT_POWDERY, EXPERIMENT_REMOVAL_ENERGY, wilson

#: significant digits of a new speed (its directory name, v<speed>)
SPEED_DIGITS = 3


def _seen(df: pd.DataFrame, phenomenon: str) -> pd.Series:
    """Per impact: did it show ``phenomenon`` (removal: any particle removed; bounce: the incident left)."""
    if phenomenon == "removal":
        return df["removed"].gt(0)
    return df["incident"].eq("bounce")


def tried(df: pd.DataFrame, phenomenon: str) -> dict:
    """The ensemble ``df`` of one speed (every member's outcome row) as a tried speed."""
    k, n = int(_seen(df, phenomenon).sum()), len(df)
    lo, hi = wilson(k, n)
    return {"v_mps": float(df["v_mps"].iloc[0]), "k": k, "n": n, "p": k / n, "p_lo": lo, "p_hi": hi, "seen": k > 0}


def experiment(batch: str, kind: str) -> float | None:
    """The experiment's value of the edge [m/s]: Table 3.1's onset of removal, Fig 3.7's bounce range."""
    if kind == "removal_onset":
        return EXPERIMENT_REMOVAL_ENERGY.get(batch, (None, None, None))[1]
    lo, hi = EXPERIMENT_POWDERY.get(batch, {}).get("bounce", (None, None))
    return lo if kind == "bounce_low" else hi


def middle(lo: float, hi: float) -> float:
    """The bracket's geometric middle, rounded to SPEED_DIGITS significant digits (a directory's name)."""
    return float(f"{math.sqrt(lo * hi):.{SPEED_DIGITS}g}")


def start(outcomes: pd.DataFrame, batch: str, kind: str, width: float) -> dict:
    """Step 0 of ``kind`` for ``batch``: the bracket from the map's ``outcomes`` (every impact's row)."""
    phenomenon, end = KINDS[kind]
    g = outcomes[outcomes["batch"] == batch]
    rows = [tried(e, phenomenon) for _, e in g.groupby("v_mps")]
    speeds = [r["v_mps"] for r in rows]
    seen = [r["v_mps"] for r in rows if r["seen"]]
    state = {
        "batch": batch,
        "kind": kind,
        "phenomenon": phenomenon,
        "definition": f"the {end} speed at which any impact of the ensemble showed {phenomenon}",
        "width": width,
        "step": 0,
        "tried": rows,
        "lo_mps": None,
        "hi_mps": None,
        "not_located": None,
        "experiment_mps": experiment(batch, kind),
        # a mean incident of the batch (the members' masses from their kinetic energies)
        "incident_mass_kg": float((2.0 * g["incident_kinetic_energy_J"] / g["v_mps"] ** 2).mean()),
    }
    if not seen:
        state["not_located"] = f"{phenomenon} not seen at any speed of the map ({min(speeds):g}-{max(speeds):g} m/s)"
    elif end == "lowest" and min(seen) == min(speeds):
        state["not_located"] = f"{phenomenon} seen at the map's lowest speed, {min(speeds):g} m/s: the edge lies below"
    elif end == "highest" and max(seen) == max(speeds):
        state["not_located"] = f"{phenomenon} seen at the map's highest speed, {max(speeds):g} m/s: the edge lies above"
    elif end == "lowest":
        v = min(seen)
        state["lo_mps"], state["hi_mps"] = max(s for s in speeds if s < v), v
    else:
        v = max(seen)
        state["lo_mps"], state["hi_mps"] = v, min(s for s in speeds if s > v)
    return _next(state)


def _next(state: dict) -> dict:
    """Fill in the speed the next step runs (None: located, or not locatable)."""
    lo, hi, w = state["lo_mps"], state["hi_mps"], state["width"]
    done = lo is None or hi / lo <= (1.0 + w) / (1.0 - w)
    v = None if done else middle(lo, hi)
    if v is not None and not lo < v < hi:  # the rounding cannot split the bracket any more
        v = None
    state["next_mps"] = v
    state["located"] = state["not_located"] is None and v is None
    if state["located"]:
        state["edge_mps"] = math.sqrt(lo * hi)
        state["half_width"] = math.sqrt(hi / lo) - 1.0
        exp = state["experiment_mps"]
        state["deviation_from_experiment"] = state["edge_mps"] / exp - 1.0 if exp else None
    return state


def step(previous: dict, ensemble: pd.DataFrame) -> dict:
    """The step after ``previous``: its next speed's ``ensemble`` (every member's outcome row) decides
    which half of the bracket holds the edge."""
    state = {**previous, "step": previous["step"] + 1, "tried": list(previous["tried"])}
    v = previous["next_mps"]
    if v is None:  # located (or not locatable) already: the chain runs on unchanged
        return state
    t = tried(ensemble, state["phenomenon"])
    state["tried"] = sorted(state["tried"] + [t], key=lambda r: r["v_mps"])
    lowest = KINDS[state["kind"]][1] == "lowest"
    # a lower edge: seen at v -> the edge is below v; a higher edge: seen at v -> above
    if t["seen"] == lowest:
        state["hi_mps"] = v
    else:
        state["lo_mps"] = v
    return _next(state)


def begin(outcomes: pd.DataFrame, keys: list[str], width: float) -> dict:
    """Step 0 of every edge ``"batch/kind"`` of ``keys``: bracketed on the variant's map (its
    ``outcomes``)."""
    return {key: start(outcomes, *key.split("/"), width) for key in keys}


def advance(previous: dict, ensemble: pd.DataFrame | None) -> dict:
    """The step after ``previous`` (edge key -> state) for every edge at once: each edge still
    narrowing takes the rows of ``ensemble`` (the outcomes of the speeds :func:`next_speeds` asked
    for) of its own batch and speed."""
    edges = {}
    for key, s in previous.items():
        mine = None
        if s["next_mps"] is not None:
            v = s["next_mps"]
            mine = ensemble[(ensemble["batch"] == s["batch"]) & ((ensemble["v_mps"] - v).abs() <= 1e-9 * v)]
        edges[key] = step(s, mine)
    return edges


def next_speeds(edges: dict) -> list[tuple[str, float]]:
    """The (batch, speed) ensembles the step after ``edges`` runs, each once (two edges of a batch
    may ask for the same speed), in the edges' order."""
    return list(dict.fromkeys((s["batch"], s["next_mps"]) for s in edges.values() if s["next_mps"] is not None))


def describe(edges: dict) -> str:
    """One line per edge for the job's log: its bracket, its next speed, located or why not."""

    def state(s: dict) -> str:
        return f"located at {s['edge_mps']:.4g} m/s" if s["located"] else s["not_located"] or "narrowing"

    return "; ".join(
        f"{key}: {s['lo_mps']}-{s['hi_mps']} m/s, next {s['next_mps']}, {state(s)}" for key, s in edges.items()
    )


def read_table(finals: dict, keys: dict) -> pd.DataFrame:
    """:func:`table` of the last steps' files ``finals`` (variant -> path), each variant's rows in the
    order of its ``keys`` (variant -> its edge keys: batch by batch, the kinds in their order; the
    files' keys are sorted)."""
    states = {}
    for variant, path in finals.items():
        edges = json.loads(Path(path).read_text())["edges"]
        states[variant] = [edges[key] for key in keys[variant]]
    return table(states)


def table(states: dict) -> pd.DataFrame:
    """One row per variant, batch and edge: the located speed with its bracket, the kinetic energy of
    a mean incident there (removal onset: Table 3.1's quantity), the experiment's value and the
    deviation, and the probabilities with 95 % intervals at the bracket's ends."""
    rows = []
    for variant, st in states.items():
        for s in st:
            ends = {r["v_mps"]: r for r in s["tried"]}
            lo, hi = ends.get(s["lo_mps"]), ends.get(s["hi_mps"])
            rows.append(
                {
                    "variant": variant,
                    "batch": s["batch"],
                    "edge": s["kind"],
                    "phenomenon": s["phenomenon"],
                    "edge_mps": s.get("edge_mps"),
                    "bracket_lo_mps": s["lo_mps"],
                    "bracket_hi_mps": s["hi_mps"],
                    "half_width": s.get("half_width"),
                    "speeds_tried": len(s["tried"]),
                    "p_at_lo": lo["p"] if lo else None,
                    "p_at_lo_95": f"{lo['p_lo']:.2f}-{lo['p_hi']:.2f}" if lo else None,
                    "p_at_hi": hi["p"] if hi else None,
                    "p_at_hi_95": f"{hi['p_lo']:.2f}-{hi['p_hi']:.2f}" if hi else None,
                    "kinetic_energy_J": 0.5 * s["incident_mass_kg"] * s["edge_mps"] ** 2
                    if s.get("edge_mps") and s.get("incident_mass_kg")
                    else None,
                    "experiment_mps": s["experiment_mps"],
                    "deviation_from_experiment": s.get("deviation_from_experiment"),
                    "not_located": s["not_located"],
                }
            )
    return pd.DataFrame(rows)
