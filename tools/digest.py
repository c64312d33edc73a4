"""A digest of every result a workflow wrote, to show that a change (a refactor, a fault and its
recovery) changed no result.

    .venv/bin/python tools/digest.py results > before.json          # sha256 of every result file
    .venv/bin/python tools/digest.py --compare before.json after.json  # which differ; exit 1 if any

A file's digest is the sha256 of its content as a reader sees it, without what differs between two
runs of the same definition in two checkouts: a gzipped file (dumps, logs, restarts) by its
uncompressed bytes (gzip's header holds a time); a JSON file (summaries, run records) parsed, with the
checkout's path written as ``<checkout>``, the hashes of the deck and its includes
(``provenance.deck_sha256``, ``includes_sha256``, ``materials_include_sha256``: a change of their
comments changes them; the dumps show whether the runs changed) left out, the include texts a run
record keeps (``inputs.files``) and ``.in`` files without their comment lines, the path of the code's
checkout written as ``<source>`` when given (``--source``) and, in a run record (``run.json``), its
``launch`` (wall time and launch attempts) too; every other text file with the
checkout's path replaced; a binary file (figures) as it is. Left out are the source stamps
(``results/.sources``: hashes of the sources, which a refactor changes by design), the engines' logs
(``log.*``: they hold the loop's timings; what a run printed is in its run record), the HTML reports
(timings too) and scratch directories.
"""

from __future__ import annotations

import argparse
import gzip
import hashlib
import json
import sys
from pathlib import Path

#: paths under the results tree that are not results
SKIP_PARTS = {".sources"}
SKIP_SUFFIXES = (".html", ".zip")
TEXT_SUFFIXES = {".csv", ".txt", ".md", ".vtk", ".vtp", ".vtu", ".pvd", ".in", ".yaml", ".rst", ".svg"}


#: the provenance's hashes of deck texts (see the module's docstring)
DECK_HASHES = ("deck_sha256", "includes_sha256", "materials_include_sha256")


def _uncommented(text: str) -> str:
    """A LIGGGHTS include's text without its comment lines (what the engine reads of it)."""
    return "\n".join(line for line in text.split("\n") if not line.lstrip().startswith("#"))


def _normalised(value, checkout: str, key: str = "", source: str | None = None):
    if isinstance(value, str):
        value = value.replace(checkout, "<checkout>")
        return value.replace(source, "<source>") if source else value
    if isinstance(value, list):
        return [_normalised(v, checkout, source=source) for v in value]
    if isinstance(value, dict):
        drop = DECK_HASHES if key == "provenance" else ()
        out = {k: _normalised(v, checkout, k, source) for k, v in value.items() if k not in drop}
        if key == "files":  # a run record's include texts (inputs.files)
            out = {k: _uncommented(v) if isinstance(v, str) else v for k, v in out.items()}
        return out
    return value


def file_digest(path: Path, checkout: str, source: str | None = None) -> str:
    """The digest of one result file (see the module's docstring)."""
    if path.suffix == ".gz":
        h = hashlib.sha256()
        with gzip.open(path, "rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b""):
                h.update(chunk)
        return h.hexdigest()
    if path.suffix == ".json":
        try:
            data = json.loads(path.read_text())
        except ValueError:
            return hashlib.sha256(path.read_bytes()).hexdigest()
        if path.name == "run.json" and isinstance(data, dict):
            data.pop("launch", None)
        text = json.dumps(_normalised(data, checkout, source=source), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()
    data = path.read_bytes()
    if path.suffix in TEXT_SUFFIXES:
        data = data.replace(checkout.encode(), b"<checkout>")
        data = data.replace(source.encode(), b"<source>") if source else data
        if path.suffix == ".in":
            data = _uncommented(data.decode(errors="replace")).encode()
    return hashlib.sha256(data).hexdigest()


def is_result(rel: Path) -> bool:
    if SKIP_PARTS & set(rel.parts) or rel.name.endswith(SKIP_SUFFIXES) or rel.name.startswith("log."):
        return False
    return not any(".tmp-" in part for part in rel.parts)


def digest_tree(results: Path, source: Path | None = None) -> dict[str, str]:
    """``{path relative to results: digest}`` of every result file under ``results``; ``source`` is
    the checkout whose code ran them, when it is not the working directory (its path is written as
    ``<source>``, so that two checkouts' trees compare)."""
    results = Path(results).resolve()
    checkout = str(results.parent)
    src = str(Path(source).resolve()) if source else None
    out = {}
    for path in sorted(results.rglob("*")):
        rel = path.relative_to(results)
        if path.is_file() and not path.is_symlink() and is_result(rel):
            out[str(rel)] = file_digest(path, checkout, src)
    return out


def compare(a: dict[str, str], b: dict[str, str]) -> dict[str, list[str]]:
    """Which paths are only in ``a``, only in ``b``, or in both with another digest."""
    return {
        "only_in_first": sorted(set(a) - set(b)),
        "only_in_second": sorted(set(b) - set(a)),
        "differ": sorted(k for k in set(a) & set(b) if a[k] != b[k]),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="+", type=Path, help="a results tree, or with --compare two digest files")
    ap.add_argument("--compare", action="store_true", help="compare two digest files written by this tool")
    ap.add_argument("--source", type=Path, help="the checkout whose code wrote the tree (its path is left out)")
    args = ap.parse_args(argv)
    if not args.compare:
        if len(args.paths) != 1:
            ap.error("one results tree")
        json.dump(digest_tree(args.paths[0], args.source), sys.stdout, indent=1, sort_keys=True)
        print()
        return 0
    if len(args.paths) != 2:
        ap.error("--compare takes two digest files")
    a, b = (json.loads(p.read_text()) for p in args.paths)
    diff = compare(a, b)
    same = len(set(a) & set(b)) - len(diff["differ"])
    print(
        f"{same} files identical; {len(diff['differ'])} differ; "
        f"{len(diff['only_in_first'])} only in the first, {len(diff['only_in_second'])} only in the second"
    )
    for kind, paths in diff.items():
        for p in paths[:50]:
            print(f"  {kind}: {p}")
    return 1 if any(diff.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
