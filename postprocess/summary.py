"""What every summary carries from its run, and how a summary is written.

A summary (collision, settled bed, impact) repeats its run record's ``parameters`` and
``provenance`` (engine, law, deck and include hashes), the ranks it ran on, and where the run is
(``run``: its directory beside the summary and how many launches it took); it is written beside
the run directory and moved into place, never half-written.
"""

from __future__ import annotations

import json
from pathlib import Path


def from_record(summary: dict, record: dict, run_dir: Path) -> dict:
    """``summary`` with the run record's parameters, provenance, ranks and run directory."""
    summary["parameters"] = record["parameters"]
    summary["provenance"] = record["provenance"]
    summary["mpi_ranks"] = record["mpi_ranks"]
    summary["run"] = {"dir": Path(run_dir).name, "launch_attempts": (record.get("launch") or {}).get("attempts")}
    return summary


def write_json(path: Path, data: dict) -> None:
    """Write ``data`` as JSON next to ``path`` and move it into place (never a half-written summary).
    Indented by one space a level: a fouling impact's summary then fits one 4 kB block of the disk
    (4.0 kB against 4.4 kB at two), and the results tree keeps thousands of them."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.partial")
    tmp.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    tmp.replace(path)
