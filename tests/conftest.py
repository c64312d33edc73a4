"""Shared fixtures: the default configuration and the built engine.

The engine tests run the real LIGGGHTS at build/bin/liggghts (`make test`
builds it first); they do not mock it.
"""
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from liggghts_inputs.config import Settings, load  # noqa: E402
from liggghts_inputs.engine import engine_path  # noqa: E402


@pytest.fixture(scope="session")
def settings() -> Settings:
    return Settings(load())


@pytest.fixture(scope="session")
def engine() -> Path:
    return engine_path()
