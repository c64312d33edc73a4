# Studies on the pipeline's own settled beds (postprocess/studies.py):
#   results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/summary.json
#       one impact on results/beds/gaebler/{bed}/ with the variant's materials
#   results/studies/friction_adhesion.csv, results/figures/study_friction_adhesion.png


rule study_friction_impact:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        bed="results/beds/gaebler/{bed}/summary.json",
    output:
        summary="results/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}/summary.json",
    params:
        definition=study_definition,
    threads: bed_ranks
    resources:
        mpi=config["mpi"]["launcher"],
        tasks=bed_ranks,
    log:
        "logs/studies/friction/{bed}/{variant}/spin{spin}/case{case}/v{v}.log",
    script:
        "scripts/study.py"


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
