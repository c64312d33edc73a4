#!/usr/bin/env python3
"""Write config/README.md: a table of every config key (meaning, unit, default) from config/schema.yaml.

    .venv/bin/python tools/config_table.py          # rewrites config/README.md
    .venv/bin/python tools/config_table.py --check  # exit 1 if config/README.md is not what it would write

The schema is the one place a key is described; this page is generated from it (tests/test_layout.py
checks that it is up to date).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "config" / "schema.yaml"
PAGE = ROOT / "config" / "README.md"
UNIT = re.compile(r"\[([^\]]+)\]")

INTRO = """# Configuration

The config is in three parts, merged in this order into one and checked as one against
`config/schema.yaml` (by the Snakefile and by `liggghts_inputs.config.load`) before any run starts:

| file | what |
|---|---|
| `config.yaml` | the thesis's study (`make figures`): materials, laws, collisions, beds, impacts, figures |
| `ledger.yaml` | the gap ledger (`make studies`, docs/ledger.md) |
| `fouling.yaml` | the fouling study (`make studies`, docs/fouling.md) |

A user's overlay is merged over them key by key (maps merged, everything else replaced), for
example the quick fouling map: `.venv/bin/snakemake -c2 --configfile config/fouling_quick.yaml
results/tables/fouling_regimes.csv`. After the schema, the physical checks (ν < 0.5, E > 0, speeds
in (0, `max_speed`], a time step of at most a twentieth of the contact time, beds that fit their
container, …) refuse a bad value with the key that is wrong. How the keys are used:
[docs/configuration.md](../docs/configuration.md).

Every key (generated from the schema by `tools/config_table.py`; a key under `a.*` is one of a map's
entries, `a[]` an item of a list):

| key | meaning | unit | default |
|---|---|---|---|
"""


def _resolve(node: dict, defs: dict) -> dict:
    ref = node.get("$ref")
    return {**defs[ref.rsplit("/", 1)[-1]], **{k: v for k, v in node.items() if k != "$ref"}} if ref else node


def keys(schema: dict | None = None) -> list[tuple[str, dict, bool]]:
    """Every key of the schema: its dotted name (``a.*`` a map's entry, ``a[]`` a list's item), its
    node (references resolved) and whether it is required (None for a map's entry or a list's item,
    which has no default of its own)."""
    schema = schema or yaml.safe_load(SCHEMA.read_text())
    defs = schema.get("$defs", {})
    out: list = []

    def walk(node: dict, key: str, required: bool) -> None:
        node = _resolve(node, defs)
        if key:
            out.append((key, node, required))
        need = set(node.get("required", []))
        for name, child in (node.get("properties") or {}).items():
            walk(child, f"{key}.{name}" if key else name, name in need)
        extra = node.get("additionalProperties")
        if isinstance(extra, dict) and (extra.get("properties") or extra.get("$ref")):
            walk(extra, f"{key}.*", None)
        items = node.get("items")
        if isinstance(items, dict) and (items.get("properties") or items.get("$ref")):
            walk(items, f"{key}[]", None)

    walk(schema, "", False)
    return out


def _row(key: str, node: dict, required: bool | None) -> tuple[str, str, str, str]:
    desc = " ".join(str(node.get("description", "")).split())
    unit = UNIT.search(desc)
    default = json.dumps(node["default"]) if "default" in node else ""
    if len(default) > 60:
        default = default[:57] + "…"
    default = f"`{default}`" if default else ("required" if required else "")
    return key, desc.replace("|", "\\|"), unit.group(1) if unit else "", default.replace("|", "\\|")


def page() -> str:
    rows = [_row(*k) for k in keys()]
    return INTRO + "".join(f"| `{k}` | {d} | {u} | {v} |\n" for k, d, u, v in rows)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args(argv)
    text = page()
    if a.check:
        if PAGE.read_text() != text:
            print(f"{PAGE.relative_to(ROOT)} is out of date: run tools/config_table.py", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(text)
    print(f"wrote {PAGE.relative_to(ROOT)} ({text.count(chr(10))} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
