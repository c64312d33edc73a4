# Beds and impacts on them (thesis 4.2.2), each a simulation job (.../run/run.json: the run
# directory with its dumps and log) and an analysis job (.../summary.json beside it):
#   results/beds/{law}/{bed}/                          settled bed (run/bed.restart.gz)
#   results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/
#       one impact, run until its rebound is known
#   results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/
#       a picture sequence (run/dump.frames.gz, and run/dump.contacts.gz if the sequence asks for them)
# {bed} is <material>-<particles per odd layer>x1x<layers>[-rect][-on-<bottom>], e.g. nylon-42x1x9,
# steel_100Cr6-5x1x3-rect, nylon-42x1x9-on-bottom_E1e6; {incident} is a material name.
# Simulation jobs carry Snakemake's MPI convention (resources mpi, tasks); analyses run locally.


rule settle_bed_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        calibration=settle_calibration,
    output:
        record="results/beds/{law}/{bed}/run/run.json",
    log:
        "logs/beds/{law}/{bed}.run.log",
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=digested(settling_definition),
    run:
        st = SETTINGS.settling(wildcards.law, wildcards.bed)
        log_path = job_log(log[0], f"settling {wildcards.law}/{wildcards.bed} on {resources.tasks} rank(s)")
        simulate_settling(
            st, Path(output.record).parent, ranks=int(resources.tasks), launcher=resources.mpi, job_log=log_path
        )


rule settle_bed:
    input:
        record="results/beds/{law}/{bed}/run/run.json",
        sources=SUMMARY_STAMP,
    output:
        summary="results/beds/{law}/{bed}/summary.json",
    log:
        "logs/beds/{law}/{bed}.log",
    localrule: True
    run:
        st = SETTINGS.settling(wildcards.law, wildcards.bed, resolve=False)
        s = summarise_settling(st, Path(input.record).parent)
        job_log(
            log[0],
            f"kinetic energy {s['kinetic_energy_J']} J, max overlap {s['max_overlap_m']} m, "
            f"{s['yielded_contacts']} yielded contacts, valid: {s['valid']}",
        )


rule impact_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        calibration=impact_calibration,
        bed="results/beds/{law}/{bed}/run/run.json",
    output:
        record="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/run/run.json",
    log:
        "logs/impacts/{law}/{bed}/{incident}/case{case}/v{v}.run.log",
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=digested(impact_definition),
    run:
        run_impact_job(wildcards, input, output, resources, log)


rule impact:
    input:
        record="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/run/run.json",
        bed="results/beds/{law}/{bed}/summary.json",
        sources=SUMMARY_STAMP,
    output:
        summary="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/summary.json",
    log:
        "logs/impacts/{law}/{bed}/{incident}/case{case}/v{v}.log",
    localrule: True
    run:
        summarise_impact_job(wildcards, input, log)


rule sequence_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        calibration=impact_calibration,
        bed="results/beds/{law}/{bed}/run/run.json",
    output:
        record="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/run/run.json",
    log:
        "logs/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}.run.log",
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=digested(impact_definition),
    run:
        run_impact_job(wildcards, input, output, resources, log)


rule sequence:
    input:
        record="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/run/run.json",
        bed="results/beds/{law}/{bed}/summary.json",
        sources=SUMMARY_STAMP,
    output:
        summary="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json",
    log:
        "logs/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}.log",
    localrule: True
    run:
        summarise_impact_job(wildcards, input, log)


def impact_figure_targets():
    """Every impact summary the figures of `make figures` read."""
    none = SimpleNamespace()
    return (
        ratio_table_inputs(none)
        + laws_bed_inputs(none)
        + list(steel_bed_inputs(none).values())
        + list(compliant_bottom_inputs(none).values())
    )


# The figures' impacts on one bed (every case and speed they need, with one law and incident) as
# one engine job and one analysis job (common.smk ensembles); any other impact runs alone (above).
for _name, _members in ensembles(impact_figure_targets(), IMPACT_TARGET, ("law", "bed", "incident")).items():
    _w0 = _members[0][1]
    _ranks = SETTINGS.ranks_for(_w0.bed)

    rule:
        name:
            f"impacts_run__{_name}"
        input:
            engine=ENGINE,
            sources=RUN_STAMP,
            calibration=sorted({t for _, w in _members for t in impact_calibration(w)}),
            bed=f"results/beds/{_w0.law}/{_w0.bed}/run/run.json",
        output:
            records=[run_record_path(p) for p, _ in _members],
        log:
            f"logs/impacts/{_name}.run.log",
        threads: _ranks
        resources:
            mpi=config["mpi"]["launcher"] if _ranks > 1 else "",
            tasks=_ranks,
            cpus_per_task=1,
        params:
            members=[vars(w) for _, w in _members],
            definition=lambda _w, d=digest(json.dumps([impact_definition(w) for _, w in _members])): d,
        run:
            log_path = job_log(log[0], f"{len(params.members)} impacts on {resources.tasks} rank(s)")
            for w, record in zip(params.members, output.records):
                simulate_impact(
                    _impact_plan(Wildcards(**w)),
                    Path(input.bed).parent,
                    Path(record).parent,
                    ranks=int(resources.tasks),
                    launcher=resources.mpi,
                    job_log=log_path,
                )

    rule:
        name:
            f"impacts__{_name}"
        input:
            records=[run_record_path(p) for p, _ in _members],
            bed=f"results/beds/{_w0.law}/{_w0.bed}/summary.json",
            sources=SUMMARY_STAMP,
        output:
            summaries=[p for p, _ in _members],
        log:
            f"logs/impacts/{_name}.log",
        localrule: True
        params:
            members=[vars(w) for _, w in _members],
        run:
            lines = []
            for w, record in zip(params.members, input.records):
                s = summarise_impact(
                    _impact_plan(Wildcards(**w), resolve=False), Path(record).parent, bed_summary=input.bed
                )
                lines.append(
                    f"case{w['case']} v{w['v']}: velocity ratio {s['velocity_ratio']}, engine failure: "
                    f"{s.get('engine_failure', 'none')}"
                )
            job_log(log[0], "\n".join(lines))

    workflow.ruleorder(f"impacts_run__{_name}", "impact_run")
    workflow.ruleorder(f"impacts__{_name}", "impact")
