"""Shared fixtures: the default configuration and the built engine.

The engine tests run the real LIGGGHTS at build/bin/liggghts (`make test`
builds it first); they do not mock it.
"""

import copy
import functools
from pathlib import Path

import pytest

from liggghts_inputs.config import Settings, load
from liggghts_inputs.engine.launch import engine_path

ROOT = Path(__file__).resolve().parent.parent


@functools.cache
def _shipped() -> dict:
    return load()


def shipped_config() -> dict:
    """A copy of the shipped config, loaded and checked (config.load) once a test process: a test
    that changes it changes its own copy."""
    return copy.deepcopy(_shipped())


@pytest.fixture(scope="session")
def settings() -> Settings:
    return Settings(shipped_config())


@pytest.fixture(scope="session")
def engine() -> Path:
    return engine_path()


#: test modules that run MPI or the SLURM cluster throughout
MPI_MODULES = {"test_workflow_mpi", "test_slurm"}
SLURM_MODULES = {"test_slurm"}


#: the test files that take longest, longest first (their tests' summed durations on 2026-12-18:
#: `pytest --junitxml`, 111, 63, 47, 46, 34, 26, 17, 16, 16 s; every other file under 10 s). `make test`
#: runs the files on two workers, whole (`--dist loadfile`), in this order (`--no-loadscope-reorder`:
#: xdist would order them by their number of tests), so that no long file starts last
LONGEST_FIRST = (
    "test_every_target",
    "test_bad_input",
    "test_slurm",
    "test_poured",
    "test_concurrency",
    "test_fouling",
    "test_workflow_split",
    "test_single_contact",
    "test_ledger",
    "test_workflow_mpi",
)


def pytest_collection_modifyitems(config, items):
    """The longest files first (LONGEST_FIRST; the rest as collected), and markers by what a test
    needs, so that `pytest -m "not engine"` runs in seconds without the engine: `engine` (it uses
    the engine fixture, directly or through another fixture), `mpi` (it runs on two ranks: its name
    says so, or its module runs MPI throughout), `slurm` (the local SLURM cluster, profiles/slurm)."""
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.module.__name__.rsplit(".", 1)[-1], len(rank)))  # stable
    for item in items:
        module = item.module.__name__.rsplit(".", 1)[-1]
        if "engine" in item.fixturenames or module in MPI_MODULES:
            item.add_marker(pytest.mark.engine)
        if module in MPI_MODULES or any(k in item.name for k in ("two_ranks", "two_processes")):
            item.add_marker(pytest.mark.mpi)
        if module in SLURM_MODULES:
            item.add_marker(pytest.mark.slurm)


@pytest.fixture(autouse=True)
def _engine_only_when_marked(request, monkeypatch):
    """A test not marked `engine` that starts the engine fails, saying so: the marker is what
    `pytest -m "not engine"` selects by, so it must be true."""
    if request.node.get_closest_marker("engine") is None:
        import liggghts_inputs.engine.launch as launcher

        def refuse(*args, **kwargs):
            raise AssertionError(f"{request.node.nodeid} starts the engine: it must use the engine fixture")

        monkeypatch.setattr(launcher, "_launch", refuse)
