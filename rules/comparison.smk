# The contact laws side by side (thesis law, stock hertz, hooke, thornton_ning; chapter-2 models).


rule laws_restitution:
    input:
        laws_restitution_inputs,
    output:
        png=report(
            "results/figures/laws_restitution.png",
            caption="report/laws_restitution.rst",
            category="Contact laws",
        ),
        csv="results/figures/laws_restitution.csv",
    log:
        "logs/figures/laws_restitution.log",
    script:
        "scripts/comparison.py"


rule laws_velocity_ratio:
    input:
        laws_bed_inputs,
    output:
        png=report(
            "results/figures/laws_velocity_ratio.png",
            caption="report/laws_velocity_ratio.rst",
            category="Contact laws",
        ),
        csv="results/figures/laws_velocity_ratio.csv",
    log:
        "logs/figures/laws_velocity_ratio.log",
    script:
        "scripts/comparison.py"


rule laws_steel_bed:
    input:
        "results/tables/steel_bed.csv",
    output:
        png=report(
            "results/figures/laws_steel_bed.png",
            caption="report/laws_steel_bed.rst",
            category="Contact laws",
        ),
    log:
        "logs/figures/laws_steel_bed.log",
    script:
        "scripts/comparison.py"


rule laws_snapshot:
    input:
        unpack(laws_snapshot_inputs),
    output:
        png=report(
            "results/figures/laws_bed_8ms.png",
            caption="report/laws_snapshot.rst",
            category="Contact laws",
        ),
    log:
        "logs/figures/laws_snapshot.log",
    script:
        "scripts/comparison.py"


rule law_comparison:
    input:
        restitution="results/figures/laws_restitution.csv",
        ratio="results/figures/laws_velocity_ratio.csv",
        steel="results/tables/steel_bed.csv",
    output:
        csv=report(
            "results/tables/law_comparison.csv",
            caption="report/law_comparison.rst",
            category="Contact laws",
        ),
        html=report(
            "results/tables/law_comparison.html",
            caption="report/law_comparison.rst",
            category="Contact laws",
        ),
    log:
        "logs/figures/law_comparison.log",
    script:
        "scripts/comparison.py"
