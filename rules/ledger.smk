# The gap ledger (liggghts_inputs/studies/ledger.py plans its runs, postprocess/ledger.py draws them): each
# entry of config ledger.entries is the pipeline under a few config changes; it runs only what they
# change and shares every other run with the pipeline or an earlier entry:
#   results/ledger/{entry}/beds/{bed}/run/run.json          a bed the entry settles differently
#   results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/run/run.json   an impact it runs differently
#   results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/summary.json   every impact of every entry
#   results/tables/ledger.csv, results/figures/ledger.png


def ledger_settling_definition(wildcards):
    s = SETTINGS.entry(wildcards.entry)
    return json.dumps(
        {
            "parameters": s.settling(ledger.LAW, wildcards.bed, resolve=False).parameters(),
            "ranks": bed_ranks(wildcards),
        },
        sort_keys=True,
    )


def ledger_impact_definition(wildcards):
    imp = ledger.impact(SETTINGS, wildcards.entry, wildcards.bed, wildcards.case, wildcards.v)
    return json.dumps(
        {"parameters": imp.parameters(), "rebound": imp.rebound, "ranks": bed_ranks(wildcards)}, sort_keys=True
    )


def ledger_impact_inputs(wildcards):
    bed = ledger.bed_run(SETTINGS, wildcards.entry, wildcards.bed)
    return {
        "record": ledger.impact_run(SETTINGS, wildcards.entry, wildcards.bed, wildcards.case, wildcards.v),
        "bed": str(Path(bed).parent.parent / "summary.json"),
    }


# On a cluster (profiles/slurm) an entry's bed and the impacts on it are one job (a Snakemake job
# group: one connected part of the DAG per job; groups are ignored when run locally): the imperfect
# beds settle in a second or two, and an `sbatch` job of its own held a slot for some 15 s more
# (bench/README.md). The profile's group-components can put several beds in one job.
LEDGER_GROUP = "ledger_bed"


rule ledger_bed_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
    output:
        record="results/ledger/{entry}/beds/{bed}/run/run.json",
    log:
        "logs/ledger/{entry}/beds/{bed}.run.log",
    group:
        LEDGER_GROUP
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=digested(ledger_settling_definition),
    run:
        st = SETTINGS.entry(wildcards.entry).settling(ledger.LAW, wildcards.bed)
        log_path = job_log(
            log[0], f"ledger {wildcards.entry}: settling {wildcards.bed} on {resources.tasks} rank(s)"
        )
        simulate_settling(
            st, Path(output.record).parent, ranks=int(resources.tasks), launcher=resources.mpi, job_log=log_path
        )


rule ledger_bed:
    input:
        record="results/ledger/{entry}/beds/{bed}/run/run.json",
        sources=SUMMARY_STAMP,
    output:
        summary="results/ledger/{entry}/beds/{bed}/summary.json",
    log:
        "logs/ledger/{entry}/beds/{bed}.log",
    localrule: True
    run:
        st = SETTINGS.entry(wildcards.entry).settling(ledger.LAW, wildcards.bed, resolve=False)
        s = summarise_settling(st, Path(input.record).parent)
        job_log(
            log[0],
            f"kinetic energy {s['kinetic_energy_J']} J, max overlap {s['max_overlap_m']} m, "
            f"{s['yielded_contacts']} yielded contacts, valid: {s['valid']}",
        )


rule ledger_impact_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        bed=lambda w: ledger.bed_run(SETTINGS, w.entry, w.bed),
    output:
        record="results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/run/run.json",
    log:
        "logs/ledger/{entry}/impacts/{bed}/case{case}/v{v}.run.log",
    group:
        LEDGER_GROUP
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=digested(ledger_impact_definition),
    run:
        w = wildcards
        imp = ledger.impact(SETTINGS, w.entry, w.bed, w.case, w.v)
        log_path = job_log(log[0], f"ledger {w.entry}: impact {dict(w)} on {resources.tasks} rank(s)")
        simulate_impact(
            imp,
            Path(input.bed).parent,
            Path(output.record).parent,
            ranks=int(resources.tasks),
            launcher=resources.mpi,
            job_log=log_path,
        )


rule ledger_impact:
    input:
        unpack(ledger_impact_inputs),
        sources=SUMMARY_STAMP,
    output:
        summary="results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/summary.json",
    log:
        "logs/ledger/{entry}/impacts/{bed}/case{case}/v{v}.log",
    localrule: True
    params:
        definition=digested(ledger_impact_definition),
    run:
        w = wildcards
        imp = ledger.impact(SETTINGS, w.entry, w.bed, w.case, w.v)
        dest = Path(output.summary).parent
        s = summarise_impact(imp, Path(input.record).parent, dest=dest, bed_summary=input.bed)
        add_ledger_entry(output.summary, w.entry, input.record)
        job_log(log[0], f"ledger {w.entry}: velocity ratio {s['velocity_ratio']} (run {input.record})")


rule ledger:
    input:
        ledger_inputs,
    output:
        csv=report("results/tables/ledger.csv", caption="report/ledger.rst", category="Studies"),
        versus=report("results/tables/ledger_vs_thesis.csv", caption="report/ledger.rst", category="Studies"),
        png=report("results/figures/ledger.png", caption="report/ledger.rst", category="Studies"),
    log:
        "logs/ledger/ledger.log",
    script:
        "scripts/ledger.py"


def ledger_pair(wildcards):
    return ledger.group_pair(wildcards.eb)


def ledger_group_constraint(pairs):
    return "|".join(re.escape(f"{e}/impacts/{b}") for e, b in pairs)


def ledger_group_definition(wildcards, members):
    entry, bed = ledger_pair(wildcards)
    return json.dumps(
        [ledger_impact_definition(Wildcards(entry=entry, bed=bed, case=str(c), v=str(v))) for c, v in members]
    )


def ledger_pair_wildcards(wildcards):
    """The {eb} wildcard as the entry and bed wildcards of the one-run rules (bed_ranks, bed_launcher)."""
    entry, bed = ledger_pair(wildcards)
    return Wildcards(entry=entry, bed=bed)


def ledger_record_path(e, b, c, v):
    return run_record_path(ledger.impact_summary_path(e, b, c, v))


# An entry's own impacts on one bed (every case and speed) are one engine job, and every impact of
# an entry on one bed (its own and those it shares) one analysis job: one rule each for all the
# ensembles of the same members, `{eb}` = `<entry>/impacts/<bed>`; any other ledger target runs
# alone (rules above).
_own_groups = ledger.groups(
    {e: {b: m for b, m in beds.items() if len(m) >= 2} for e, beds in ledger.own_ensembles(SETTINGS).items()}
)
for _i, (_members, _pairs) in enumerate(_own_groups):

    rule:
        name:
            f"ledger_impacts_run__{len(_members)}_{_i}"
        input:
            engine=ENGINE,
            sources=RUN_STAMP,
            bed=lambda w: ledger.bed_run(SETTINGS, *ledger_pair(w)),
        output:
            records=ledger.group_template(_members, _pairs, ledger_record_path),
        log:
            "logs/ledger/{eb}.run.log",
        wildcard_constraints:
            eb=ledger_group_constraint(_pairs),
        group:
            LEDGER_GROUP
        threads: lambda w: bed_ranks(ledger_pair_wildcards(w))
        resources:
            mpi=lambda w: bed_launcher(ledger_pair_wildcards(w)),
            tasks=lambda w: bed_ranks(ledger_pair_wildcards(w)),
            cpus_per_task=1,
        params:
            members=[[c, v] for c, v in _members],
            definition=lambda w, m=_members: digest(ledger_group_definition(w, m)),
        run:
            entry, bed = ledger_pair(wildcards)
            log_path = job_log(
                log[0], f"ledger {entry}: {len(params.members)} impacts on {bed} on {resources.tasks} rank(s)"
            )
            for (c, v), record in zip(params.members, output.records):
                simulate_impact(
                    ledger.impact(SETTINGS, entry, bed, c, v),
                    Path(input.bed).parent,
                    Path(record).parent,
                    ranks=int(resources.tasks),
                    launcher=resources.mpi,
                    job_log=log_path,
                )

    workflow.ruleorder(f"ledger_impacts_run__{len(_members)}_{_i}", "ledger_impact_run")


# every impact of an entry on a bed, analysed in one job
_all_groups = ledger.groups(ledger.all_ensembles(SETTINGS))
for _i, (_members, _pairs) in enumerate(_all_groups):

    rule:
        name:
            f"ledger_impacts__{len(_members)}_{_i}"
        input:
            records=lambda w, m=_members: [ledger.impact_run(SETTINGS, *ledger_pair(w), c, v) for c, v in m],
            bed=lambda w: str(Path(ledger.bed_run(SETTINGS, *ledger_pair(w))).parent.parent / "summary.json"),
            sources=SUMMARY_STAMP,
        output:
            summaries=ledger.group_template(_members, _pairs, ledger.impact_summary_path),
        log:
            "logs/ledger/{eb}.log",
        wildcard_constraints:
            eb=ledger_group_constraint(_pairs),
        localrule: True
        params:
            members=[[c, v] for c, v in _members],
            definition=lambda w, m=_members: digest(ledger_group_definition(w, m)),
        run:
            entry, bed = ledger_pair(wildcards)
            lines = []
            for (c, v), record, summary in zip(params.members, input.records, output.summaries):
                imp = ledger.impact(SETTINGS, entry, bed, c, v)
                s = summarise_impact(imp, Path(record).parent, dest=Path(summary).parent, bed_summary=input.bed)
                add_ledger_entry(summary, entry, record)
                lines.append(f"case{c} v{v}: velocity ratio {s['velocity_ratio']} (run {record})")
            job_log(log[0], "\n".join(lines))

    workflow.ruleorder(f"ledger_impacts__{len(_members)}_{_i}", "ledger_impact")
