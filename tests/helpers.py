"""A run and its summary in one call, as the workflow's two jobs do them (simulation, then analysis).

``dest`` gets the summary; the run directory is ``dest/run`` (as in results/).
"""
from pathlib import Path

from liggghts_inputs.collision import simulate as simulate_collision
from liggghts_inputs.impact import simulate_impact, simulate_settling
from postprocess.collision import summarise as summarise_collision
from postprocess.dump import dump_file
from postprocess.impact import summarise_impact, summarise_settling


def run(col, dest: Path) -> dict:
    """A collision: simulate into dest/run, summarise into dest."""
    return summarise_collision(col, simulate_collision(col, Path(dest) / "run"))


def settle(st, dest: Path, **kw) -> dict:
    """Settle a bed into dest/run, summarise into dest."""
    return summarise_settling(st, simulate_settling(st, Path(dest) / "run", **kw))


def impact(imp, bed: Path, dest: Path, **kw) -> dict:
    """An impact on the bed settled into ``bed`` (its run directory bed/run), summarised into dest."""
    return summarise_impact(imp, simulate_impact(imp, Path(bed) / "run", Path(dest) / "run", **kw))


def dump(dest: Path, name: str) -> Path:
    """The dump ``name`` of the run summarised in ``dest``."""
    return dump_file(Path(dest) / "run", name)


def assert_settled(st, s: dict, history_fraction: float = 0.01) -> None:
    """README's guarantees for a settled bed, walls included: kinetic energy below 1e-9 of a 1 m/s
    incident's; every particle-particle and particle-wall contact's largest overlap so far
    (delta_max in the law's history) under ``history_fraction`` of its own pair's elastic limit
    (eq 4.8); no contact yielded (R_c = 0 in every history); contacts with particles and walls."""
    ke_incident = 0.5 * st.incident.mass * 1.0 ** 2
    assert s["valid"] and s["particles"] == st.bed.n_particles
    assert s["kinetic_energy_J"] < 1e-9 * ke_incident
    assert s["contacts"] > 0 and s["wall_contacts"] > 0
    assert s["max_history_overlap_m"] < history_fraction * s["elastic_limit_overlap_m"]
    assert s["max_wall_history_overlap_fraction"] < history_fraction
    assert s["max_wall_overlap_fraction"] < history_fraction
    assert s["yielded_contacts"] == 0 and s["yielded_wall_contacts"] == 0
