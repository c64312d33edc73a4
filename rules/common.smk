# Helpers shared by the rules files; the checked configuration and the target lists.
# liggghts_inputs/ turns the config into runs and launches them (the simulation jobs);
# postprocess/ reads their run directories (the analysis jobs, and the figures).
import json
import re
import sys
import threading
import time
from types import SimpleNamespace

from rules.scheduler import install as install_scheduler_fix

# Snakemake's scheduler otherwise wakes once a second for every job that has finished (rules/scheduler.py)
install_scheduler_fix()

from rules import locks

# a killed workflow's locks are removed by the next one, and one workflow's end removes only its own
# (rules/locks.py); before Snakemake checks the locks, which it does once the jobs are planned
locks.install()
for _stale in locks.clear_stale():
    print(f"removed the lock of a killed workflow: {_stale}", file=sys.stderr)

from liggghts_inputs.config import (
    KINDS,
    Settings,
    check_target_number,
    part as config_part,
    collision_path,
    impact_path,
    oblique_path,
    run_record_path,
    sequence_path,
)
from liggghts_inputs.studies import friction, ledger, thesis
from liggghts_inputs.beds import LABEL_WILDCARD as BED_NAME
from liggghts_inputs.runs.collision import simulate as simulate_collision
from liggghts_inputs.engine import scratch
from liggghts_inputs.engine.launch import ENGINE
from liggghts_inputs.runs.impact import simulate_impact, simulate_settling
from liggghts_inputs.engine.provenance import sha256_text
from postprocess.collision import summarise as summarise_collision
from postprocess.impact import summarise_impact, summarise_settling
from postprocess.oblique import summarise as summarise_oblique
from postprocess.summary import write_json

# physical checks of the configuration (materials, speeds, time step) before any run
SETTINGS = Settings(config, where="config/config.yaml")

MATERIAL_NAME = "[A-Za-z][A-Za-z0-9_]*"
# the numbers a target names (v, theta, case, spin, step): any name passes the wildcard, and the run's
# definition refuses one that is not a number with what a valid one looks like
# (liggghts_inputs.config.TARGET_NUMBERS), where a constraint would only give "No rule to produce"
TARGET_NUMBER = "[^/]+"


# A run's params hold its definition as a digest: Snakemake stores a job's params in the metadata
# record of each of its outputs and reads them back to plan every run, and the full JSON of an
# ensemble's 20 impacts made each record 41 kB (some 60 MB of records for the studies' 1 500 and
# more fouling impacts alone). The sha256 of the definition changes whenever the definition does, so a config change
# still reruns what it changes; the full definition is in each run's run.json (parameters).
def digest(definition):
    """The params entry of a run: ``sha256:`` and the hex digest of its definition (a JSON string)."""
    return "sha256:" + sha256_text(definition)


def digested(definition_function):
    """A params function returning :func:`digest` of ``definition_function``'s definition."""

    def params(wildcards):
        return digest(definition_function(wildcards))

    return params


def collision_definition(wildcards):
    """Checks the collision a target names (unknown law or material, bad speed) and returns its
    full definition (materials, deck variables), so that a config change reruns what it changes."""
    col = SETTINGS.collision(wildcards.law, wildcards.kind, wildcards.a, wildcards.b, wildcards.v, resolve=False)
    return json.dumps(col.parameters(), sort_keys=True)


def collision_calibration(wildcards):
    """For a stock law with calibrated restitution: the thesis-law collision of the pair at the
    reference speed (its restitution is fed to the stock law)."""
    col = SETTINGS.collision(wildcards.law, wildcards.kind, wildcards.a, wildcards.b, wildcards.v, resolve=False)
    return SETTINGS.calibration_targets(col.law, col.types(), SETTINGS.PAIRS[wildcards.kind])


def settle_calibration(wildcards):
    st = SETTINGS.settling(wildcards.law, wildcards.bed, resolve=False)
    return SETTINGS.calibration_targets(st.law, st.bed.atom_types(st.incident), SETTINGS.PAIRS["settle"])


def impact_calibration(wildcards):
    imp = _impact_plan(wildcards, resolve=False)
    types = imp.settling.bed.atom_types(imp.projectile)
    return SETTINGS.calibration_targets(imp.settling.law, types, SETTINGS.PAIRS["impact"])


# modules that only decide which runs exist and which they share (a run's definition, its params,
# holds everything they pass on): editing them reruns no simulation. The studies (liggghts_inputs/
# studies/: their targets and plans) and the single contact (an input of its own rule)
PLANNING_ONLY = {"single_contact.py"}
PLANNING_PACKAGES = {"studies"}
# what a simulation depends on besides the engine and its config entries: liggghts_inputs/, its
# decks and the code that writes their variables and launches them (never the analysis)
_INPUTS = Path(workflow.basedir, "liggghts_inputs")
RUN_SOURCES = sorted(
    str(p)
    for p in _INPUTS.rglob("*")
    if p.is_file()
    and (p.name.startswith("in.") or p.suffix in (".in", ".py"))
    and "__pycache__" not in p.parts
    and p.name not in PLANNING_ONLY
    and not PLANNING_PACKAGES & set(p.relative_to(_INPUTS).parts)
)  # (not what a deck run by hand leaves there: log.liggghts, restarts, dumps)
# what a summary depends on besides its run: the modules that read dumps and measure them (a
# change here re-analyses every run and plans no simulation; figure code is tracked by Snakemake)
SUMMARY_SOURCES = [
    str(Path(workflow.basedir, "postprocess", m)) for m in ("collision.py", "dump.py", "impact.py", "summary.py")
]
# Each run and summary job depends on one stamp of those sources (rules/engine.smk: their hashes),
# not on the thirty files themselves: the same reruns when a source changes, a thirtieth of the
# files for Snakemake to check for every job (with thousands of jobs, its scheduling time).
RUN_STAMP = "results/.sources/run.json"
SUMMARY_STAMP = "results/.sources/summary.json"

# matplotlib (its mathtext parser) and VTK are not thread-safe, and `run:` blocks run in Snakemake's
# own threads (profile force-use-threads): every `run:` block that draws holds this lock (a `script:`
# runs in a process of its own)
DRAWING = threading.Lock()


class Wildcards(SimpleNamespace):
    """One run's wildcards, as Snakemake's wildcards object offers them to the helpers below (by
    attribute, and keys())."""

    def keys(self):
        return vars(self).keys()


class LazyModule:
    """A module imported when a job first uses it, not when the workflow is parsed (every
    `snakemake` call, a dry run too, would pay for its imports)."""

    def __init__(self, name):
        self._name = name

    def __getattr__(self, attr):
        import importlib

        return getattr(importlib.import_module(self._name), attr)


def ensembles(paths, pattern, key):
    """The target summaries ``paths`` that ``pattern`` (a regex with named groups, the wildcards of
    one run) matches, as ensembles that share the groups named in ``key``: {name: [(path,
    wildcards)]}, in the order given, ensembles of two or more only (one run alone is a job of its
    own rule). Each ensemble is one engine job and one analysis job (the ``*_run_<name>`` and
    ``*_<name>`` rules): a job per run would make Snakemake's own scheduling, not the engine, the
    larger part of a sweep's time."""
    groups = {}
    for p in dict.fromkeys(paths):
        m = re.fullmatch(pattern, p)
        if m:
            groups.setdefault(tuple(m.group(k) for k in key), []).append((p, Wildcards(**m.groupdict())))
    return {re.sub(r"[^A-Za-z0-9]+", "_", "_".join(k)): members for k, members in groups.items() if len(members) > 1}


#: what a run's summary path is made of (liggghts_inputs.config's collision_path, impact_path, ...)
_SPEED_TOKEN = r"v(?P<v>[0-9.]+)"
COLLISION_TARGET = (
    rf"results/collisions/(?P<law>\w+)/(?P<kind>[\w-]+)/(?P<a>\w+)-(?P<b>\w+)/{_SPEED_TOKEN}/summary\.json"
)
IMPACT_TARGET = (
    rf"results/impacts/(?P<law>\w+)/(?P<bed>[^/]+)/(?P<incident>\w+)/case(?P<case>[0-9]+)/{_SPEED_TOKEN}"
    r"/summary\.json"
)
OBLIQUE_TARGET = (
    rf"results/oblique/(?P<law>\w+)/(?P<kind>[\w-]+)/(?P<a>\w+)-(?P<b>\w+)/{_SPEED_TOKEN}"
    r"/theta(?P<theta>[0-9.]+)/summary\.json"
)


def job_log(path, what):
    """The job's log, begun with what the job does (a simulation's then gets the launcher's progress
    lines, liggghts_inputs.engine.launch; an analysis's says what it measured)."""
    log = Path(path)
    log.parent.mkdir(parents=True, exist_ok=True)
    log.write_text(f"{time.strftime('%Y-%m-%d %H:%M:%S')} {what}\n")
    return log


def _impact_plan(w, resolve=True):
    return SETTINGS.impact(w.law, w.bed, w.incident, w.case, w.v, sequence=getattr(w, "seq", None), resolve=resolve)


def run_impact_job(w, input, output, resources, log):
    """Rules impact_run and sequence_run: one impact on a settled bed's run directory."""
    simulate_impact(
        _impact_plan(w),
        Path(input.bed).parent,
        Path(output.record).parent,
        ranks=int(resources.tasks),
        launcher=resources.mpi,
        job_log=job_log(log[0], f"impact {dict(w)} on {resources.tasks} rank(s)"),
    )


def summarise_impact_job(w, input, log):
    """Rules impact and sequence: the summary of one impact run."""
    s = summarise_impact(_impact_plan(w, resolve=False), Path(input.record).parent, bed_summary=input.bed)
    job_log(
        log[0],
        f"velocity ratio {s['velocity_ratio']}, {s['n_contacts']} contacts, run {s['t_end_s']} s, "
        f"engine failure: {s.get('engine_failure', 'none')}",
    )


def bed_ranks(wildcards):
    """MPI ranks of a bed's runs (config mpi, under a ledger entry's changes when the target names
    one), checked against the bed (Snakemake resources.tasks)."""
    settings = SETTINGS.entry(wildcards.entry) if "entry" in wildcards.keys() else SETTINGS
    return settings.ranks_for(wildcards.bed)


def bed_launcher(wildcards):
    """Snakemake's resources.mpi of a bed run: the MPI launcher (config mpi.launcher) of a run on
    several ranks, nothing for a serial one (a cluster executor treats a job with `mpi` as an MPI
    job, which needs tasks > 1)."""
    return config["mpi"]["launcher"] if bed_ranks(wildcards) > 1 else ""


def settling_definition(wildcards):
    """Checks the bed a target names (material, size) and returns its full definition."""
    st = SETTINGS.settling(wildcards.law, wildcards.bed, resolve=False)
    return json.dumps({"parameters": st.parameters(), "ranks": SETTINGS.ranks_for(wildcards.bed)}, sort_keys=True)


def impact_definition(wildcards):
    """Checks the impact a target names (case, speed, bed width) and returns its full definition."""
    imp = _impact_plan(wildcards, resolve=False)
    return json.dumps({"parameters": imp.parameters(), "ranks": SETTINGS.ranks_for(wildcards.bed)}, sort_keys=True)


# the runs each figure of the thesis's study reads (liggghts_inputs/studies/thesis.py)
def fig4_9_inputs(wildcards):
    return thesis.fig4_9(SETTINGS)


def fig4_10_inputs(wildcards):
    return thesis.fig4_10(SETTINGS)


def ratio_table_inputs(wildcards):
    return thesis.ratio_table(SETTINGS)


def positions_inputs(wildcards):
    return thesis.positions(SETTINGS, wildcards.case)


def vectors_inputs(wildcards):
    return thesis.vectors(SETTINGS)


def regions_inputs(wildcards):
    return thesis.regions(SETTINGS)


def bed3d_inputs(wildcards):
    return thesis.bed3d(SETTINGS)


def steel_bed_inputs(wildcards):
    return thesis.steel_bed(SETTINGS)


def bare_bottom_inputs(wildcards):
    return thesis.bare_bottom(SETTINGS)


def compliant_bottom_inputs(wildcards):
    return thesis.compliant_bottom(SETTINGS)


def fig4_1_inputs(wildcards):
    return thesis.fig4_1(SETTINGS)


def restitution_inputs(wildcards):
    return thesis.restitution(SETTINGS)


def energy_inputs(wildcards):
    return thesis.energy(SETTINGS)


def laws_restitution_inputs(wildcards):
    return thesis.laws_restitution(SETTINGS)


def laws_bed_inputs(wildcards):
    return thesis.laws_bed(SETTINGS)


def laws_snapshot_inputs(wildcards):
    return thesis.laws_snapshot(SETTINGS)


def study_definition(wildcards):
    """Checks the study impact a target names and returns its full definition."""
    imp = friction.variant_impact(
        SETTINGS, wildcards.bed, wildcards.variant, wildcards.spin, wildcards.case, wildcards.v
    )
    return json.dumps({"parameters": imp.parameters(), "ranks": SETTINGS.ranks_for(wildcards.bed)}, sort_keys=True)


def study_friction_inputs(wildcards):
    return friction.impacts(SETTINGS)


def ledger_inputs(wildcards):
    return ledger.impacts(SETTINGS)


def add_ledger_entry(summary_path, entry, record):
    """A ledger impact's summary with its entry (item, label, hypothesis, changes) and the run it
    analysed (the entry's own, or the pipeline's or an earlier entry's when it is the same run)."""
    s = json.loads(Path(summary_path).read_text())
    e = config["ledger"]["entries"][entry]
    s["ledger"] = {
        "entry": entry,
        "item": e["item"],
        "label": e["label"],
        "hypothesis": e["hypothesis"],
        "set": e["set"],
        "run_record": str(record),
        "shared_run": str(Path(record).parent.parent) != str(Path(summary_path).parent),
    }
    write_json(Path(summary_path), s)
