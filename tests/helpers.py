"""A run and its summary in one call, as the workflow's two jobs do them (simulation, then analysis).

``dest`` gets the summary; the run directory is ``dest/run`` (as in results/).
"""

import shutil
from pathlib import Path

import pytest

from liggghts_inputs.runs.collision import simulate as simulate_collision
from liggghts_inputs.runs.impact import simulate_impact, simulate_settling
from postprocess.collision import summarise as summarise_collision
from postprocess.dump import dump_file
from postprocess.impact import summarise_impact, summarise_settling


def run(col, dest: Path) -> dict:
    """A collision: simulate into dest/run, summarise into dest."""
    return summarise_collision(col, simulate_collision(col, Path(dest) / "run"))


def settle(st, dest: Path, **kw) -> dict:
    """Settle a bed into dest/run, summarise into dest; the returned summary also names the run
    directory (``run_dir``, not in summary.json)."""
    run_dir = simulate_settling(st, Path(dest) / "run", **kw)
    return {**summarise_settling(st, run_dir), "run_dir": str(run_dir)}


def impact(imp, bed: Path, dest: Path, **kw) -> dict:
    """An impact on the bed settled into ``bed`` (its run directory bed/run), summarised into dest."""
    return summarise_impact(imp, simulate_impact(imp, Path(bed) / "run", Path(dest) / "run", **kw))


def dump(dest: Path, name: str) -> Path:
    """The dump ``name`` of the run summarised in ``dest``."""
    return dump_file(Path(dest) / "run", name)


def assert_settled(st, s: dict, history_fraction: float = 0.01) -> None:
    """The guarantees for a settled bed (docs/outputs.md), walls included: kinetic energy below 1e-9 of a 1 m/s
    incident's; every particle-particle and particle-wall contact's largest overlap so far
    (delta_max in the law's history) under ``history_fraction`` of its own pair's elastic limit
    (eq 4.8); no contact yielded (R_c = 0 in every history); contacts with particles and walls."""
    ke_incident = 0.5 * st.incident.mass * 1.0**2
    assert s["valid"] and s["particles"] == st.bed.n_particles
    assert s["kinetic_energy_J"] < 1e-9 * ke_incident
    assert s["contacts"] > 0 and s["wall_contacts"] > 0
    assert s["max_history_overlap_m"] < history_fraction * s["elastic_limit_overlap_m"]
    assert s["max_wall_history_overlap_fraction"] < history_fraction
    assert s["max_wall_overlap_fraction"] < history_fraction
    assert s["yielded_contacts"] == 0 and s["yielded_wall_contacts"] == 0
    assert_overlap_is_the_geometry(s)


def assert_overlap_is_the_geometry(s: dict) -> None:
    """The settled bed's largest particle-particle overlap (``max_overlap_m``, the engine's contact
    compute) is the largest r_i + r_j - |x_i - x_j| of the settled positions (1e-6 relative): the
    overlap column is the overlap, whatever history the law keeps."""
    import numpy as np
    from scipy.spatial.distance import pdist

    from postprocess.dump import read_dump

    tr = read_dump(dump_file(Path(s["run_dir"]), "dump.settled"))
    bed = tr["type"][0] == 1
    x = np.column_stack([tr[c][0][bed] for c in ("x", "y", "z")])
    r = tr["radius"][0][bed]
    overlap = (r[:, None] + r[None, :])[np.triu_indices(len(r), 1)] - pdist(x)
    assert s["max_overlap_m"] > 0
    assert s["max_overlap_m"] == pytest.approx(float(overlap.max()), rel=1e-6)


#: what a copy of the workflow needs (its runs use this checkout's engine through build/)
WORKFLOW_FILES = ("Snakefile", "config", "rules", "profiles", "liggghts_inputs", "postprocess", "custom_contact")


def copy_workflow(work: Path) -> Path:
    """A copy of the workflow in ``work`` whose build/ is this checkout's (the one engine: its rule
    finds it up to date), so that a test may edit the copy's files and run it."""
    root = Path(__file__).resolve().parent.parent
    for name in WORKFLOW_FILES:
        src = root / name
        if src.is_dir():
            shutil.copytree(src, work / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, work / name)
    (work / "build").symlink_to(root / "build")
    return work
