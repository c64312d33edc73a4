# Studies on the pipeline's own settled beds (liggghts_inputs/studies.py plans the runs,
# postprocess/studies.py draws them):
#   results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/run/run.json
#       one impact on results/beds/gaebler/{bed}/run/ with the variant's materials
#   results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/summary.json  its summary
#   results/studies/friction_adhesion.csv, results/figures/study_friction_adhesion.png


rule study_friction_impact_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        bed="results/beds/gaebler/{bed}/run/run.json",
    output:
        record="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/run/run.json",
    params:
        definition=study_definition,
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    log:
        "logs/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}.run.log",
    run:
        w = wildcards
        imp = studies.variant_impact(SETTINGS, w.bed, w.variant, w.spin, w.case, w.v)
        log_path = job_log(log[0], f"study impact {dict(w)} on {resources.tasks} rank(s)")
        simulate_impact(imp, Path(input.bed).parent, Path(output.record).parent, ranks=int(resources.tasks),
                        launcher=resources.mpi, job_log=log_path)


rule study_friction_impact:
    input:
        record="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/run/run.json",
        bed="results/beds/gaebler/{bed}/summary.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/summary.json",
    localrule: True
    log:
        "logs/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}.log",
    run:
        w = wildcards
        imp = studies.variant_impact(SETTINGS, w.bed, w.variant, w.spin, w.case, w.v)
        s = summarise_impact(imp, Path(input.record).parent, bed_summary=input.bed)
        job_log(log[0], f"velocity ratio {s['velocity_ratio']}")


rule study_friction:
    input:
        study_friction_inputs,
    output:
        csv=report(
            "results/studies/friction_adhesion.csv",
            caption="report/study_friction.rst",
            category="Studies",
        ),
        png=report(
            "results/figures/study_friction_adhesion.png",
            caption="report/study_friction.rst",
            category="Studies",
        ),
    log:
        "logs/studies/friction_adhesion.log",
    script:
        "scripts/study.py"
