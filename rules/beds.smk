# Beds and impacts on them (thesis 4.2.2):
#   results/beds/{law}/{bed}/summary.json                    settled bed (beside bed.restart)
#   results/impacts/{law}/{bed}/case{case}/v{v}/summary.json one impact, run until its rebound is known
#   results/sequences/{law}/{bed}/case{case}/v{v}/{seq}/     a picture sequence (dump.frames)
# {bed} is <material>-<particles per odd layer>x1x<layers>, e.g. nylon-42x1x9.


rule settle_bed:
    input:
        engine=ENGINE,
    output:
        summary="results/beds/{law}/{bed}/summary.json",
        restart="results/beds/{law}/{bed}/bed.restart",
    params:
        label=settling_label,
    log:
        "logs/beds/{law}/{bed}.log",
    script:
        "scripts/settle_bed.py"


rule impact:
    input:
        engine=ENGINE,
        bed="results/beds/{law}/{bed}/summary.json",
    output:
        summary="results/impacts/{law}/{bed}/case{case}/v{v}/summary.json",
    params:
        label=impact_label,
    log:
        "logs/impacts/{law}/{bed}/case{case}/v{v}.log",
    script:
        "scripts/run_impact.py"


rule sequence:
    input:
        engine=ENGINE,
        bed="results/beds/{law}/{bed}/summary.json",
    output:
        summary="results/sequences/{law}/{bed}/case{case}/v{v}/{seq}/summary.json",
    params:
        label=impact_label,
    log:
        "logs/sequences/{law}/{bed}/case{case}/v{v}/{seq}.log",
    script:
        "scripts/run_impact.py"
