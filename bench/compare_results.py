"""Compare two results trees run by run: which velocity ratios and restitutions moved, and by how much.

    .venv/bin/python bench/compare_results.py OLD/results NEW/results

For a change of the engine or the law: run `make figures` in a clone of each version (docs/ledger.md,
"What moved"), then compare. Every impact summary (velocity_ratio) and collision summary
(restitution) present in both trees is compared; the largest changes are listed, and a count and
the largest change per law and kind of bed.
"""

import argparse
import json
from collections import defaultdict
from pathlib import Path


def pairs(old: Path, new: Path, sub: str, key: str):
    for f in sorted((new / sub).rglob("summary.json")):
        g = old / f.relative_to(new)
        if not g.exists():
            continue
        a, b = json.loads(g.read_text()).get(key), json.loads(f.read_text()).get(key)
        if a is not None and b is not None:
            yield str(f.relative_to(new / sub).parent), a, b


def kind(path: str) -> str:
    law, bed = path.split("/")[:2]
    return f"{law}, {'steel bed' if 'steel_100Cr6' in bed else 'compliant bottom' if '-on-' in bed else 'nylon beds'}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--top", type=int, default=10)
    args = ap.parse_args()
    for sub, key in (("impacts", "velocity_ratio"), ("collisions", "restitution")):
        rows = [(b - a, path, a, b) for path, a, b in pairs(args.old, args.new, sub, key)]
        moved = [r for r in rows if abs(r[0]) > 1e-12]
        print(f"{sub}: {len(rows)} compared, {len(moved)} moved ({key})")
        for d, path, a, b in sorted(moved, key=lambda r: -abs(r[0]))[: args.top]:
            print(f"  {d:+.5f}  {a:.5f} -> {b:.5f}  {path}")
        if sub == "impacts":
            groups = defaultdict(list)
            for d, path, _, _ in rows:
                groups[kind(path)].append(abs(d))
            for k, v in sorted(groups.items()):
                print(f"  {k}: {sum(x > 1e-12 for x in v)} of {len(v)} moved, largest {max(v):.2g}")


if __name__ == "__main__":
    main()
