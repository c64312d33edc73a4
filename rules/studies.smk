# Studies on the pipeline's own settled beds (liggghts_inputs/studies/friction.py plans the runs,
# postprocess/studies.py draws them):
#   results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/run/run.json
#       one impact on results/beds/gaebler/{bed}/run/ with the variant's materials
#   results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/summary.json  its summary
#   results/studies/friction_adhesion.csv, results/figures/study_friction_adhesion.png


rule study_friction_impact_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        bed="results/beds/gaebler/{bed}/run/run.json",
    output:
        record="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/run/run.json",
    log:
        "logs/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}.run.log",
    threads: bed_ranks
    resources:
        mpi=bed_launcher,
        tasks=bed_ranks,
        cpus_per_task=1,
    params:
        definition=digested(study_definition),
    run:
        w = wildcards
        imp = friction.variant_impact(SETTINGS, w.bed, w.variant, w.spin, w.case, w.v)
        log_path = job_log(log[0], f"study impact {dict(w)} on {resources.tasks} rank(s)")
        simulate_impact(
            imp,
            Path(input.bed).parent,
            Path(output.record).parent,
            ranks=int(resources.tasks),
            launcher=resources.mpi,
            job_log=log_path,
        )


rule study_friction_impact:
    input:
        record="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/run/run.json",
        bed="results/beds/gaebler/{bed}/summary.json",
        sources=SUMMARY_STAMP,
    output:
        summary="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/summary.json",
    log:
        "logs/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}.log",
    localrule: True
    run:
        w = wildcards
        imp = friction.variant_impact(SETTINGS, w.bed, w.variant, w.spin, w.case, w.v)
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


# The study's impacts on one bed (every variant, spin and speed) as one engine job and one analysis
# job (common.smk ensembles); any other study target runs alone (rules above).
STUDY_TARGET = (
    r"results/studies/friction/(?P<bed>[^/]+)/(?P<variant>\w+)/spin(?P<spin>[01])/case(?P<case>[0-9]+)/"
    r"v(?P<v>[0-9.]+)/summary\.json"
)
for _name, _members in ensembles(friction.impacts(SETTINGS), STUDY_TARGET, ("bed",)).items():
    _bed = _members[0][1].bed
    _ranks = SETTINGS.ranks_for(_bed)

    rule:
        name:
            f"study_friction_impacts_run__{_name}"
        input:
            engine=ENGINE,
            sources=RUN_STAMP,
            bed=f"results/beds/gaebler/{_bed}/run/run.json",
        output:
            records=[run_record_path(p) for p, _ in _members],
        log:
            f"logs/studies/friction/{_name}.run.log",
        threads: _ranks
        resources:
            mpi=config["mpi"]["launcher"] if _ranks > 1 else "",
            tasks=_ranks,
            cpus_per_task=1,
        params:
            members=[vars(w) for _, w in _members],
            definition=lambda _w, d=digest(json.dumps([study_definition(w) for _, w in _members])): d,
        run:
            log_path = job_log(log[0], f"{len(params.members)} study impacts on {resources.tasks} rank(s)")
            for w, record in zip(params.members, output.records):
                imp = friction.variant_impact(SETTINGS, w["bed"], w["variant"], w["spin"], w["case"], w["v"])
                simulate_impact(
                    imp,
                    Path(input.bed).parent,
                    Path(record).parent,
                    ranks=int(resources.tasks),
                    launcher=resources.mpi,
                    job_log=log_path,
                )

    rule:
        name:
            f"study_friction_impacts__{_name}"
        input:
            records=[run_record_path(p) for p, _ in _members],
            bed=f"results/beds/gaebler/{_bed}/summary.json",
            sources=SUMMARY_STAMP,
        output:
            summaries=[p for p, _ in _members],
        log:
            f"logs/studies/friction/{_name}.log",
        localrule: True
        params:
            members=[vars(w) for _, w in _members],
        run:
            lines = []
            for w, record in zip(params.members, input.records):
                imp = friction.variant_impact(SETTINGS, w["bed"], w["variant"], w["spin"], w["case"], w["v"])
                s = summarise_impact(imp, Path(record).parent, bed_summary=input.bed)
                lines.append(f"{w['variant']} spin{w['spin']} v{w['v']}: velocity ratio {s['velocity_ratio']}")
            job_log(log[0], "\n".join(lines))

    workflow.ruleorder(f"study_friction_impacts_run__{_name}", "study_friction_impact_run")
    workflow.ruleorder(f"study_friction_impacts__{_name}", "study_friction_impact")
