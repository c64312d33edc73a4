# The gap ledger (liggghts_inputs/ledger.py plans its runs, postprocess/ledger.py draws them): each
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


rule ledger_bed_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
    output:
        record="results/ledger/{entry}/beds/{bed}/run/run.json",
    log:
        "logs/ledger/{entry}/beds/{bed}.run.log",
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=ledger_settling_definition,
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
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=ledger_impact_definition,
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
        definition=ledger_impact_definition,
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


def ledger_ensembles():
    """{entry: {bed: [(case, v), ...]}}: every impact each entry runs itself (not shared with the
    pipeline or an earlier entry), by bed."""
    out = {}
    led = config["ledger"]
    for e in ledger.entries(SETTINGS):
        for n in led["layers"]:
            for label in ledger.beds(SETTINGS, e, n):
                for c in led["cases"]:
                    for v in ledger.speeds(SETTINGS, e):
                        own = run_record_path(ledger.impact_summary_path(e, label, c, v))
                        if ledger.impact_run(SETTINGS, e, label, c, v) == own:
                            out.setdefault(e, {}).setdefault(label, []).append((c, v))
    return out


# An entry's own impacts on one bed (every case and speed) are one engine job, and every impact of
# an entry on one bed (its own and those it shares) one analysis job (common.smk ensembles); any
# other ledger target runs alone (rules above).
for _entry, _beds in ledger_ensembles().items():
    for _bed, _members in _beds.items():
        if len(_members) < 2:
            continue
        _name = re.sub(r"[^A-Za-z0-9]+", "_", f"{_entry}_{_bed}")
        _ranks = SETTINGS.entry(_entry).ranks_for(_bed)

        rule:
            name:
                f"ledger_impacts_run__{_name}"
            input:
                engine=ENGINE,
                sources=RUN_STAMP,
                bed=ledger.bed_run(SETTINGS, _entry, _bed),
            output:
                records=[run_record_path(ledger.impact_summary_path(_entry, _bed, c, v)) for c, v in _members],
            log:
                f"logs/ledger/{_entry}/impacts/{_bed}.run.log",
            threads: _ranks
            resources:
                mpi=config["mpi"]["launcher"] if _ranks > 1 else "",
                tasks=_ranks,
                cpus_per_task=1,
            params:
                entry=_entry,
                bed=_bed,
                members=[[c, v] for c, v in _members],
                definition=lambda _w, d=json.dumps(
                    [
                        ledger_impact_definition(Wildcards(entry=_entry, bed=_bed, case=str(c), v=str(v)))
                        for c, v in _members
                    ]
                ): d,
            run:
                log_path = job_log(
                    log[0],
                    f"ledger {params.entry}: {len(params.members)} impacts on {params.bed} "
                    f"on {resources.tasks} rank(s)",
                )
                for (c, v), record in zip(params.members, output.records):
                    imp = ledger.impact(SETTINGS, params.entry, params.bed, c, v)
                    simulate_impact(
                        imp,
                        Path(input.bed).parent,
                        Path(record).parent,
                        ranks=int(resources.tasks),
                        launcher=resources.mpi,
                        job_log=log_path,
                    )

        workflow.ruleorder(f"ledger_impacts_run__{_name}", "ledger_impact_run")


# every impact of an entry on a bed, analysed in one job
for _entry in ledger.entries(SETTINGS):
    _led = config["ledger"]
    for _bed in sorted({label for n in _led["layers"] for label in ledger.beds(SETTINGS, _entry, n)}):
        _members = [(c, v) for c in _led["cases"] for v in ledger.speeds(SETTINGS, _entry)]
        _name = re.sub(r"[^A-Za-z0-9]+", "_", f"{_entry}_{_bed}")
        _bed_summary = str(Path(ledger.bed_run(SETTINGS, _entry, _bed)).parent.parent / "summary.json")

        rule:
            name:
                f"ledger_impacts__{_name}"
            input:
                records=[ledger.impact_run(SETTINGS, _entry, _bed, c, v) for c, v in _members],
                bed=_bed_summary,
                sources=SUMMARY_STAMP,
            output:
                summaries=[ledger.impact_summary_path(_entry, _bed, c, v) for c, v in _members],
            log:
                f"logs/ledger/{_entry}/impacts/{_bed}.log",
            localrule: True
            params:
                entry=_entry,
                bed=_bed,
                members=[[c, v] for c, v in _members],
                definition=lambda _w, d=json.dumps(
                    [
                        ledger_impact_definition(Wildcards(entry=_entry, bed=_bed, case=str(c), v=str(v)))
                        for c, v in _members
                    ]
                ): d,
            run:
                lines = []
                for (c, v), record, summary in zip(params.members, input.records, output.summaries):
                    imp = ledger.impact(SETTINGS, params.entry, params.bed, c, v)
                    s = summarise_impact(imp, Path(record).parent, dest=Path(summary).parent, bed_summary=input.bed)
                    add_ledger_entry(summary, params.entry, record)
                    lines.append(f"case{c} v{v}: velocity ratio {s['velocity_ratio']} (run {record})")
                job_log(log[0], "\n".join(lines))

        workflow.ruleorder(f"ledger_impacts__{_name}", "ledger_impact")
