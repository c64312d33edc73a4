"""Provenance of a result: which engine, which law, which deck, which parameters."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from liggghts_inputs.engine.launch import DECKS, ENGINE, ROOT

LAW_SOURCES = ROOT / "custom_contact" / "src"


def sha256_file(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def law_source_sha256() -> str:
    """sha256 over the law's headers, in name order (as build_engine.sh computes it)."""
    h = hashlib.sha256()
    for p in sorted(LAW_SOURCES.glob("*.h")):
        h.update(p.read_bytes())
    return h.hexdigest()


def engine_record() -> dict:
    """The engine's build record (build/engine.json written by build_engine.sh)."""
    rec = ENGINE.parent.parent / "engine.json"
    if not rec.exists():
        raise FileNotFoundError(f"{rec} missing: run `make engine`")
    return json.loads(rec.read_text())


def provenance(deck: str, includes: list[str], materials: str | None = None, restart: Path | None = None) -> dict:
    """Hashes of the engine source, the law source (as built and as checked out), the decks, and of
    a run's generated material include (``materials``, its text) and the restart it starts from."""
    eng = engine_record()
    law_now = law_source_sha256()
    if eng["law_source_sha256"] != law_now:
        raise RuntimeError(
            "build/bin/liggghts was built from other law sources than the checked-out "
            "custom_contact/src: run `make engine`"
        )
    return {
        "engine": eng["engine"],
        "engine_source_sha256": eng["engine_source_sha256"],
        "patches_sha256": eng["patches_sha256"],
        "law_source_sha256": eng["law_source_sha256"],
        "engine_key": eng["engine_key"],
        "deck": deck,
        "deck_sha256": sha256_file(DECKS / deck),
        "includes_sha256": {name: sha256_file(DECKS / name) for name in includes},
        **({"materials_include_sha256": sha256_text(materials)} if materials else {}),
        **({"bed_restart_sha256": sha256_file(restart)} if restart is not None else {}),
    }
