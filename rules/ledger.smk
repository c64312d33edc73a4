# The gap ledger (liggghts_inputs/ledger.py plans its runs, postprocess/ledger.py draws them): each
# entry of config ledger.entries is the pipeline under a few config changes; it runs only what they
# change and shares every other run with the pipeline or an earlier entry:
#   results/ledger/{entry}/beds/{bed}/run/run.json          a bed the entry settles differently
#   results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/run/run.json   an impact it runs differently
#   results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/summary.json   every impact of every entry
#   results/tables/ledger.csv, results/figures/ledger.png


def ledger_settling_definition(wildcards):
    s = SETTINGS.entry(wildcards.entry)
    return json.dumps({"parameters": s.settling(ledger.LAW, wildcards.bed, resolve=False).parameters(),
                       "ranks": bed_ranks(wildcards)}, sort_keys=True)


def ledger_impact_definition(wildcards):
    imp = ledger.impact(SETTINGS, wildcards.entry, wildcards.bed, wildcards.case, wildcards.v)
    return json.dumps({"parameters": imp.parameters(), "rebound": imp.rebound,
                       "ranks": bed_ranks(wildcards)}, sort_keys=True)


def ledger_impact_inputs(wildcards):
    bed = ledger.bed_run(SETTINGS, wildcards.entry, wildcards.bed)
    return {"record": ledger.impact_run(SETTINGS, wildcards.entry, wildcards.bed, wildcards.case, wildcards.v),
            "bed": str(Path(bed).parent.parent / "summary.json")}


rule ledger_bed_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
    output:
        record="results/ledger/{entry}/beds/{bed}/run/run.json",
    params:
        definition=ledger_settling_definition,
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    log:
        "logs/ledger/{entry}/beds/{bed}.run.log",
    run:
        st = SETTINGS.entry(wildcards.entry).settling(ledger.LAW, wildcards.bed)
        log_path = job_log(log[0], f"ledger {wildcards.entry}: settling {wildcards.bed} on {resources.tasks} rank(s)")
        simulate_settling(st, Path(output.record).parent, ranks=int(resources.tasks), launcher=resources.mpi,
                          job_log=log_path)


rule ledger_bed:
    input:
        record="results/ledger/{entry}/beds/{bed}/run/run.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/ledger/{entry}/beds/{bed}/summary.json",
    localrule: True
    log:
        "logs/ledger/{entry}/beds/{bed}.log",
    run:
        st = SETTINGS.entry(wildcards.entry).settling(ledger.LAW, wildcards.bed, resolve=False)
        s = summarise_settling(st, Path(input.record).parent)
        job_log(log[0], f"kinetic energy {s['kinetic_energy_J']} J, max overlap {s['max_overlap_m']} m, "
                        f"{s['yielded_contacts']} yielded contacts, valid: {s['valid']}")


rule ledger_impact_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        bed=lambda w: ledger.bed_run(SETTINGS, w.entry, w.bed),
    output:
        record="results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/run/run.json",
    params:
        definition=ledger_impact_definition,
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    log:
        "logs/ledger/{entry}/impacts/{bed}/case{case}/v{v}.run.log",
    run:
        w = wildcards
        imp = ledger.impact(SETTINGS, w.entry, w.bed, w.case, w.v)
        log_path = job_log(log[0], f"ledger {w.entry}: impact {dict(w)} on {resources.tasks} rank(s)")
        simulate_impact(imp, Path(input.bed).parent, Path(output.record).parent, ranks=int(resources.tasks),
                        launcher=resources.mpi, job_log=log_path)


rule ledger_impact:
    input:
        unpack(ledger_impact_inputs),
        sources=SUMMARY_SOURCES,
    output:
        summary="results/ledger/{entry}/impacts/{bed}/case{case}/v{v}/summary.json",
    params:
        definition=ledger_impact_definition,
    localrule: True
    log:
        "logs/ledger/{entry}/impacts/{bed}/case{case}/v{v}.log",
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
