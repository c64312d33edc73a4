# Beds and impacts on them (thesis 4.2.2), each a simulation job (.../run/run.json: the run
# directory with its dumps and log) and an analysis job (.../summary.json beside it):
#   results/beds/{law}/{bed}/                          settled bed (run/bed.restart)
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
        sources=RUN_SOURCES,
        calibration=settle_calibration,
    output:
        record="results/beds/{law}/{bed}/run/run.json",
    params:
        definition=settling_definition,
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    log:
        "logs/beds/{law}/{bed}.run.log",
    run:
        st = SETTINGS.settling(wildcards.law, wildcards.bed)
        log_path = job_log(log[0], f"settling {wildcards.law}/{wildcards.bed} on {resources.tasks} rank(s)")
        simulate_settling(st, Path(output.record).parent, ranks=int(resources.tasks), launcher=resources.mpi,
                          job_log=log_path)


rule settle_bed:
    input:
        record="results/beds/{law}/{bed}/run/run.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/beds/{law}/{bed}/summary.json",
    localrule: True
    log:
        "logs/beds/{law}/{bed}.log",
    run:
        st = SETTINGS.settling(wildcards.law, wildcards.bed, resolve=False)
        s = summarise_settling(st, Path(input.record).parent)
        job_log(log[0], f"kinetic energy {s['kinetic_energy_J']} J, max overlap {s['max_overlap_m']} m, "
                        f"{s['yielded_contacts']} yielded contacts, valid: {s['valid']}")


rule impact_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=impact_calibration,
        bed="results/beds/{law}/{bed}/run/run.json",
    output:
        record="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/run/run.json",
    params:
        definition=impact_definition,
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    log:
        "logs/impacts/{law}/{bed}/{incident}/case{case}/v{v}.run.log",
    run:
        run_impact_job(wildcards, input, output, resources, log)


rule impact:
    input:
        record="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/run/run.json",
        bed="results/beds/{law}/{bed}/summary.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/summary.json",
    localrule: True
    log:
        "logs/impacts/{law}/{bed}/{incident}/case{case}/v{v}.log",
    run:
        summarise_impact_job(wildcards, input, log)


rule sequence_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=impact_calibration,
        bed="results/beds/{law}/{bed}/run/run.json",
    output:
        record="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/run/run.json",
    params:
        definition=impact_definition,
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    log:
        "logs/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}.run.log",
    run:
        run_impact_job(wildcards, input, output, resources, log)


rule sequence:
    input:
        record="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/run/run.json",
        bed="results/beds/{law}/{bed}/summary.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json",
    localrule: True
    log:
        "logs/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}.log",
    run:
        summarise_impact_job(wildcards, input, log)
