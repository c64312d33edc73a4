# Beds and impacts on them (thesis 4.2.2):
#   results/beds/{law}/{bed}/summary.json                    settled bed (beside bed.restart)
#   results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/summary.json
#       one impact, run until its rebound is known
#   results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json
#       a picture sequence (dump.frames, and dump.contacts if the sequence asks for them)
# {bed} is <material>-<particles per odd layer>x1x<layers>[-rect][-on-<bottom>], e.g. nylon-42x1x9,
# steel_100Cr6-5x1x3-rect, nylon-42x1x9-on-bottom_E1e6; {incident} is a material name.


rule settle_bed:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=settle_calibration,
    output:
        summary="results/beds/{law}/{bed}/summary.json",
        restart="results/beds/{law}/{bed}/bed.restart",
    params:
        definition=settling_definition,
    threads: bed_ranks
    resources:
        mpi=config["mpi"]["launcher"],
        tasks=bed_ranks,
    log:
        "logs/beds/{law}/{bed}.log",
    script:
        "scripts/settle_bed.py"


rule impact:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=impact_calibration,
        bed="results/beds/{law}/{bed}/summary.json",
    output:
        summary="results/impacts/{law}/{bed}/{incident}/case{case}/v{v}/summary.json",
    params:
        definition=impact_definition,
    threads: bed_ranks
    resources:
        mpi=config["mpi"]["launcher"],
        tasks=bed_ranks,
    log:
        "logs/impacts/{law}/{bed}/{incident}/case{case}/v{v}.log",
    script:
        "scripts/run_impact.py"


rule sequence:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=impact_calibration,
        bed="results/beds/{law}/{bed}/summary.json",
    output:
        summary="results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json",
    params:
        definition=impact_definition,
    threads: bed_ranks
    resources:
        mpi=config["mpi"]["launcher"],
        tasks=bed_ranks,
    log:
        "logs/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}.log",
    script:
        "scripts/run_impact.py"
