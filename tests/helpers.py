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
