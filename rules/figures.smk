# Figures of the single collisions (thesis Figs 4.1, 4.4, 4.5 and restitution vs speed),
# each a PNG for the report with the numbers behind it as CSV.


rule fig4_1:
    input:
        fig4_1_inputs,
    output:
        png=report(
            "results/figures/fig4_1_contact_time.png",
            caption="report/fig4_1.rst",
            category="Single collisions",
        ),
        csv="results/figures/fig4_1_contact_time.csv",
    log:
        "logs/figures/fig4_1.log",
    script:
        "scripts/figures.py"


rule fig4_4:
    input:
        energy_inputs,
    output:
        png=report(
            "results/figures/fig4_4_force_overlap.png",
            caption="report/fig4_4.rst",
            category="Single collisions",
        ),
        csv="results/figures/fig4_4_force_overlap.csv",
    log:
        "logs/figures/fig4_4.log",
    script:
        "scripts/figures.py"


rule fig4_5:
    input:
        energy_inputs,
    output:
        png=report(
            "results/figures/fig4_5_energies.png",
            caption="report/fig4_5.rst",
            category="Single collisions",
        ),
        csv="results/figures/fig4_5_energies.csv",
    log:
        "logs/figures/fig4_5.log",
    script:
        "scripts/figures.py"


rule restitution:
    input:
        restitution_inputs,
    output:
        png=report(
            "results/figures/restitution_vs_speed.png",
            caption="report/restitution.rst",
            category="Single collisions",
        ),
        csv="results/figures/restitution_vs_speed.csv",
    log:
        "logs/figures/restitution.log",
    script:
        "scripts/figures.py"
