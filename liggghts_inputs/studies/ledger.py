"""The gap ledger (docs/ledger.md): why the thesis's DEM, its experiment and this package disagree on the
nylon beds.

Each entry of config ``ledger.entries`` is a hypothesis with a physical or numerical reason, and its
``set``: config changes merged into the pipeline's config (:func:`liggghts_inputs.config.merged`),
nothing else: the entry's runs are the pipeline's runs under that config. Its impacts (thesis law,
``ledger.layers`` x ``ledger.cases`` x ``ledger.speeds``) are the targets

    results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/summary.json

Runs are shared wherever they are the same: an entry whose settled bed has the same definition as
the pipeline's (or an earlier entry's) impacts that bed, and an entry whose impact has the same
definition (an entry that changes only the analysis, such as the rebound's definition) analyses the
pipeline's (or the earlier entry's) run. The simulations an entry adds are only those it changes:

    results/ledger/{entry}/beds/{bed}/run/            a bed the entry settles differently
    results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/run/   an impact the entry runs differently

The table and figure are :mod:`postprocess.ledger` (rule ``ledger``).
"""

from __future__ import annotations

import json

from liggghts_inputs.config import Settings, bed_path, check_target_number, impact_path, run_record_path, speed_token
from liggghts_inputs.physics.materials import InputError
from liggghts_inputs.runs.impact import Impact, Settling

#: the law of the ledger's runs (the thesis's)
LAW = "gaebler"
#: the entry that is the pipeline as configured (every other entry's changes are against it)
REFERENCE = "reference"


def _key(obj) -> str:
    return json.dumps(obj, sort_keys=True, default=str)


def _cached(fn):
    """Memoised per Settings object (the DAG asks for the same runs many times)."""

    def wrapper(settings: Settings, *args):
        cache = settings.__dict__.setdefault("_ledger_cache", {})
        key = (fn.__name__,) + tuple(str(a) for a in args)
        if key not in cache:
            cache[key] = fn(settings, *args)
        return cache[key]

    wrapper.__name__, wrapper.__doc__ = fn.__name__, fn.__doc__
    return wrapper


def entries(settings: Settings) -> list[str]:
    return list(settings.cfg["ledger"]["entries"])


@_cached
def _settling_key(settings: Settings, entry: str | None, label: str) -> str | None:
    """The definition of settling bed ``label`` under the entry's config (None: the pipeline's); None
    if that config cannot build it (a material only the entry defines)."""
    s = settings if entry is None else settings.entry(entry)
    try:
        return _key(s.settling(LAW, label, resolve=False).parameters())
    except InputError:
        return None


@_cached
def _impact_key(settings: Settings, entry: str | None, label: str, case, v) -> str | None:
    s = settings if entry is None else settings.entry(entry)
    try:
        return _key(s.impact(LAW, label, s.cfg["beds"]["incident"], case, v, resolve=False).parameters())
    except InputError:
        return None


def settling(settings: Settings, entry: str, label: str) -> Settling:
    return settings.entry(entry).settling(LAW, label, resolve=False)


def _check_names(entry: str, label: str, case, v) -> None:
    where = f"ledger impact {entry}/{label}/case{case}/v{v}"
    check_target_number("case", case, where)
    check_target_number("v", v, where)


def impact(settings: Settings, entry: str, label: str, case, v) -> Impact:
    _check_names(entry, label, case, v)
    s = settings.entry(entry)
    return s.impact(LAW, label, s.cfg["beds"]["incident"], case, v)


def beds(settings: Settings, entry: str, layers: int) -> list[str]:
    """The entry's beds of ``layers`` layers: one, or an ensemble of imperfect beds (beds.imperfect)."""
    return settings.entry(entry).bed_labels(layers)


@_cached
def _own_beds(settings: Settings, entry: str | None) -> frozenset:
    """The beds an entry (None: the pipeline) itself runs on the ledger's grid."""
    s = settings if entry is None else settings.entry(entry)
    return frozenset(label for n in settings.cfg["ledger"]["layers"] for label in s.bed_labels(n))


@_cached
def bed_run(settings: Settings, entry: str, label: str) -> str:
    """The run record of the settled bed the entry's impacts on bed ``label`` use: the pipeline's
    (results/beds/...) if the pipeline has that bed defined the same, else the first entry's that has
    it defined the same (every run lives with an entry that names its bed)."""
    key = _settling_key(settings, entry, label)
    if label in _own_beds(settings, None) and _settling_key(settings, None, label) == key:
        return run_record_path(bed_path(LAW, label))
    for other in entries(settings):
        if label in _own_beds(settings, other) and _settling_key(settings, other, label) == key:
            return f"results/ledger/{other}/beds/{label}/run/run.json"
    raise AssertionError("unreachable: the entry itself matches")


@_cached
def impact_run(settings: Settings, entry: str, label: str, case, v) -> str:
    """The run record of the entry's impact: the pipeline's or an earlier entry's of the same
    definition on the same settled bed, else its own."""
    _check_names(entry, label, case, v)
    key = (bed_run(settings, entry, label), _impact_key(settings, entry, label, case, v))
    incident = settings.cfg["beds"]["incident"]
    if label in _own_beds(settings, None):
        if (run_record_path(bed_path(LAW, label)), _impact_key(settings, None, label, case, v)) == key:
            return run_record_path(impact_path(LAW, label, incident, case, v))
    for other in entries(settings):
        if label not in _own_beds(settings, other):
            continue
        if (bed_run(settings, other, label), _impact_key(settings, other, label, case, v)) == key:
            return run_record_path(impact_summary_path(other, label, case, v))
    raise AssertionError("unreachable: the entry itself matches")


def impact_summary_path(entry: str, bed: str, case, v) -> str:
    return f"results/ledger/{entry}/impacts/{bed}/case{int(case)}/v{speed_token(v)}/summary.json"


def speeds(settings: Settings, entry: str) -> list[float]:
    """The entry's impact speeds: its own ``speeds``, else the ledger's."""
    led = settings.cfg["ledger"]
    return led["entries"][entry].get("speeds") or led["speeds"]


def impacts(settings: Settings) -> list[str]:
    """Every entry's impact summaries: its beds, cases and speeds."""
    led = settings.cfg["ledger"]
    return [
        impact_summary_path(e, label, c, v)
        for e in entries(settings)
        for n in led["layers"]
        for label in beds(settings, e, n)
        for c in led["cases"]
        for v in speeds(settings, e)
    ]


def own_ensembles(settings: Settings) -> dict[str, dict[str, list]]:
    """{entry: {bed: [(case, v), ...]}}: every impact each entry runs itself (not shared with the
    pipeline or an earlier entry), by bed."""
    out: dict[str, dict[str, list]] = {}
    led = settings.cfg["ledger"]
    for e in entries(settings):
        for n in led["layers"]:
            for label in beds(settings, e, n):
                for c in led["cases"]:
                    for v in speeds(settings, e):
                        own = run_record_path(impact_summary_path(e, label, c, v))
                        if impact_run(settings, e, label, c, v) == own:
                            out.setdefault(e, {}).setdefault(label, []).append((c, v))
    return out


def all_ensembles(settings: Settings) -> dict[str, dict[str, list]]:
    """{entry: {bed: [(case, v), ...]}}: every impact of each entry, its own and those it shares."""
    led = settings.cfg["ledger"]
    return {
        e: {
            b: [(c, v) for c in led["cases"] for v in speeds(settings, e)]
            for b in sorted({label for n in led["layers"] for label in beds(settings, e, n)})
        }
        for e in entries(settings)
    }


def groups(ensembles: dict) -> list[tuple[tuple, list[tuple[str, str]]]]:
    """[(members, [(entry, bed), ...])]: the ensembles grouped by their members, so that one rule
    stands for every ensemble of the same cases and speeds (a rule per ensemble would make hundreds
    of rules, which Snakemake matches every target against)."""
    out: dict[tuple, list] = {}
    for entry, by_bed in ensembles.items():
        for bed, members in by_bed.items():
            out.setdefault(tuple(members), []).append((entry, bed))
    return list(out.items())


#: a grouped rule's wildcard {eb}: `<entry>/impacts/<bed>`
GROUP_SEPARATOR = "/impacts/"


def group_pair(eb: str) -> tuple[str, str]:
    """(entry, bed) of a grouped rule's {eb} wildcard."""
    entry, _, bed = eb.partition(GROUP_SEPARATOR)
    return entry, bed


def group_template(members, pairs, path) -> list[str]:
    """``path(entry, bed, case, v)`` of each member with {eb} standing for `<entry>/impacts/<bed>`
    (the same for every pair of the group: its members are)."""
    e, b = pairs[0]
    prefix = f"results/ledger/{e}{GROUP_SEPARATOR}{b}/"
    out = []
    for c, v in members:
        p = path(e, b, c, v)
        if not p.startswith(prefix):
            raise ValueError(f"{p}: not under {prefix}, the group's template cannot name it")
        out.append("results/ledger/{eb}/" + p[len(prefix) :])
    return out


def targets() -> list[str]:
    """What the ledger makes: its table, the table beside the thesis's and its figure
    (:mod:`postprocess.ledger`)."""
    return ["results/tables/ledger.csv", "results/tables/ledger_vs_thesis.csv", "results/figures/ledger.png"]
