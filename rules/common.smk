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
from liggghts_inputs.studies import ledger
from liggghts_inputs.studies import friction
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
# holds everything they pass on): editing them reruns no simulation
PLANNING_ONLY = {"ledger.py", "fouling.py", "single_contact.py"}  # (the last: an input of its own rule)
# what a simulation depends on besides the engine and its config entries: liggghts_inputs/, its
# decks and the code that writes their variables and launches them (never the analysis)
RUN_SOURCES = sorted(
    str(p)
    for p in Path(workflow.basedir, "liggghts_inputs").rglob("*")
    if p.is_file()
    and (p.name.startswith("in.") or p.suffix in (".in", ".py"))
    and "__pycache__" not in p.parts
    and p.name not in PLANNING_ONLY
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


def impact_targets(layers_list, cases=None, speeds=None):
    imp, inc = config["impacts"], config["beds"]["incident"]
    return [
        impact_path(law, SETTINGS.bed_label(n), inc, c, v)
        for law in config["beds"]["laws"]
        for n in layers_list
        for c in (cases or imp["cases"])
        for v in (speeds or imp["speeds"])
    ]


def fig4_9_inputs(wildcards):
    return impact_targets([9])


def fig4_10_inputs(wildcards):
    return impact_targets([n for n in config["beds"]["layers"] if n != 9])


def ratio_table_inputs(wildcards):
    return impact_targets(config["beds"]["layers"])


def positions_inputs(wildcards):
    f = config["figures"]["positions"]
    law = config["beds"]["laws"][0]
    return sequence_path(
        law,
        SETTINGS.bed_label(f["layers"]),
        config["beds"]["incident"],
        int(check_target_number("case", wildcards.case, "figure bed_positions")),
        f["v"],
        "positions",
    )


def vectors_inputs(wildcards):
    f = config["figures"]["vectors"]
    law = config["beds"]["laws"][0]
    return sequence_path(law, SETTINGS.bed_label(f["layers"]), config["beds"]["incident"], f["case"], f["v"], "vectors")


def regions_inputs(wildcards):
    f = config["figures"]["regions"]
    law = config["beds"]["laws"][0]
    runs = [(9, v) for v in f["speeds_9_layers"]] + [(n, f["layers_at"]["v"]) for n in f["layers_at"]["layers"]]
    return [
        sequence_path(law, SETTINGS.bed_label(n), config["beds"]["incident"], f["case"], v, "at8ms") for n, v in runs
    ]


def bed3d_inputs(wildcards):
    f = config["figures"]["bed3d"]
    return sequence_path(f["law"], f["bed"], f["incident"], f["case"], f["v"], f["sequence"])


def steel_bed_inputs(wildcards):
    sb = config["steel_bed"]
    return {
        f"{law}_{kind}": (
            impact_path(law, sb["bed"], sb["incident"], 1, sb["v"])
            if kind == "impact"
            else sequence_path(law, sb["bed"], sb["incident"], 1, sb["v"], "history")
        )
        for law in sb["laws"]
        for kind in ("impact", "history")
    }


def bare_bottom_inputs(wildcards):
    b = config["bottom"]["bare"]
    return [
        collision_path(law, "sphere-wall", f"{b['incident']}-{b['wall']}", v)
        for law in config["laws"]
        for v in b["speeds"]
    ]


def compliant_bottom_inputs(wildcards):
    c, inc = config["bottom"]["compliant"], config["beds"]["incident"]
    law = config["beds"]["laws"][0]
    return {
        f"{kind}_{name}": (
            impact_path(law, SETTINGS.bed_label(c["layers"], bottom=name), inc, c["case"], c["v"])
            if kind == "impact"
            else sequence_path(law, SETTINGS.bed_label(c["layers"], bottom=name), inc, c["case"], c["v"], "bottom")
        )
        for name in c["bottoms"]
        for kind in ("impact", "sequence")
    }


def collision_targets(pairs, speeds, kind="sphere-sphere"):
    return [collision_path(law, kind, p, v) for law in config["laws"] for p in pairs for v in speeds]


def fig4_1_inputs(wildcards):
    c = config["collisions"]
    return collision_targets(c["contact_time_pairs"], c["speeds"])


def restitution_inputs(wildcards):
    c = config["collisions"]
    return collision_targets(c["restitution_pairs"], c["restitution_speeds"])


def energy_inputs(wildcards):
    c = config["collisions"]
    return [collision_path("gaebler", "sphere-sphere", c["energy_pair"], v) for v in c["energy_speeds"]]


def laws_restitution_inputs(wildcards):
    c = config["comparison"]
    out = []
    for label in c["restitution_pairs"]:
        kind = "sphere-wall" if SETTINGS.is_wall_pair(label) else "sphere-sphere"
        out += [collision_path(law, kind, label, v) for law in c["laws"] for v in c["restitution_speeds"]]
    return out


def laws_bed_inputs(wildcards):
    c, imp, inc = config["comparison"], config["impacts"], config["beds"]["incident"]
    speeds = sorted(set(imp["speeds"]) | set(c["extra_bed_speeds"]))
    return [
        impact_path(law, SETTINGS.bed_label(n), inc, case, v)
        for law in c["laws"]
        for n in config["beds"]["layers"]
        for case in imp["cases"]
        for v in speeds
    ]


def laws_snapshot_inputs(wildcards):
    c, inc = config["comparison"], config["beds"]["incident"]
    snap = c["snapshot"]
    return {
        law: sequence_path(law, SETTINGS.bed_label(snap["layers"]), inc, snap["case"], snap["v"], "at8ms")
        for law in c["laws"]
    }


def study_definition(wildcards):
    """Checks the study impact a target names and returns its full definition."""
    imp = friction.variant_impact(
        SETTINGS, wildcards.bed, wildcards.variant, wildcards.spin, wildcards.case, wildcards.v
    )
    return json.dumps({"parameters": imp.parameters(), "ranks": SETTINGS.ranks_for(wildcards.bed)}, sort_keys=True)


def study_friction_inputs(wildcards):
    return friction.study_targets(SETTINGS)


def ledger_inputs(wildcards):
    return ledger.targets(SETTINGS)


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


def paraview_targets():
    """Every picture sequence the figures use (not `history`, which dumps every step for Fig 4.11's
    force curves) as a ParaView time series: results/paraview/.../{seq}/series.pvd."""
    none = SimpleNamespace()  # the input functions below read no wildcard but positions' case
    seqs = [positions_inputs(SimpleNamespace(case=c)) for c in config["figures"]["positions"]["cases"]]
    seqs += [vectors_inputs(none)] + regions_inputs(none) + list(laws_snapshot_inputs(none).values())
    seqs += [p for k, p in compliant_bottom_inputs(none).items() if k.startswith("sequence_")]
    seqs += [bed3d_inputs(none)]
    return sorted({str(Path(p).parent).replace("results/sequences/", "results/paraview/", 1) for p in seqs})


def thesis_figures():
    """Every figure and table of the thesis's own study (`make figures`, rule all): single and
    oblique collisions, the nylon and steel beds, the bottoms, the friction study, the 3D bed, the
    laws side by side, and the ParaView series of every picture sequence."""
    names = [
        "fig4_1_contact_time",
        "fig4_4_force_overlap",
        "fig4_5_energies",
        "restitution_vs_speed",
        "fig4_9_velocity_ratio_9_layers",
        "fig4_10_velocity_ratio_7_5_layers",
    ]
    cases = config["figures"]["positions"]["cases"]
    return (
        [f"results/figures/{n}.png" for n in names + ["fig4_8_velocity_vectors", "fig4_12_regions"]]
        + [f"results/figures/bed_positions_case{c}.{ext}" for c in cases for ext in ("png", "gif")]
        + ["results/tables/velocity_ratio_vs_thesis.csv", "results/tables/regions.csv"]
        + [
            "results/figures/fig4_11_steel_bed.png",
            "results/tables/steel_bed.csv",
            "results/figures/fig3_18d_bare_bottom.png",
            "results/figures/compliant_bottom.png",
        ]
        + ["results/studies/friction_adhesion.csv", "results/figures/study_friction_adhesion.png"]
        + ["results/tables/oblique.csv", "results/figures/oblique.png"]
        + ["results/figures/bed3d.png"]
        + paraview_targets()
        + [
            "results/figures/laws_restitution.png",
            "results/figures/laws_velocity_ratio.png",
            "results/figures/laws_steel_bed.png",
            "results/figures/laws_bed_8ms.png",
            "results/tables/law_comparison.csv",
        ]
    )


#: the fouling study's tables and figures (rules/fouling.smk: one rule each)
FOULING_PRODUCTS = [
    "results/figures/fouling_regimes.png",
    "results/figures/fouling_overview.png",
    "results/tables/fouling_regimes.csv",
    "results/tables/fouling_ranges.csv",
    "results/tables/fouling_removal_energy.csv",
    "results/tables/fouling_variants.csv",
    "results/tables/fouling_calibration.csv",
    "results/figures/fouling_removal.png",
    "results/figures/fouling_sintered.png",
    "results/tables/fouling_sintered.csv",
    "results/tables/fouling_edges.csv",
    "results/figures/fouling_edges.png",
    "results/figures/fouling_bounce.png",
]


def study_figures():
    """The two large studies beyond the thesis (`make studies`, rule studies): the gap ledger and
    the fouling study (regime maps, their variants, the sintered beds)."""
    return [
        "results/tables/ledger.csv",
        "results/tables/ledger_vs_thesis.csv",
        "results/figures/ledger.png",
    ] + FOULING_PRODUCTS
