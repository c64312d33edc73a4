# Figures and tables of the bed impacts (thesis Figs 4.7-4.10, 4.12, G.1).


rule fig4_9:
    input:
        fig4_9_inputs,
    output:
        png=report(
            "results/figures/fig4_9_velocity_ratio_9_layers.png",
            caption="report/fig4_9.rst",
            category="Nylon bed",
        ),
        csv="results/figures/fig4_9_velocity_ratio_9_layers.csv",
    log:
        "logs/figures/fig4_9.log",
    script:
        "scripts/bed_figures.py"


rule fig4_10:
    input:
        fig4_10_inputs,
    output:
        png=report(
            "results/figures/fig4_10_velocity_ratio_7_5_layers.png",
            caption="report/fig4_10.rst",
            category="Nylon bed",
        ),
        csv="results/figures/fig4_10_velocity_ratio_7_5_layers.csv",
    log:
        "logs/figures/fig4_10.log",
    script:
        "scripts/bed_figures.py"


rule ratio_table:
    input:
        ratio_table_inputs,
    output:
        csv=report(
            "results/tables/velocity_ratio_vs_thesis.csv",
            caption="report/ratio_table.rst",
            category="Nylon bed",
        ),
    log:
        "logs/figures/ratio_table.log",
    script:
        "scripts/bed_figures.py"


rule positions:
    input:
        positions_inputs,
    output:
        png=report(
            "results/figures/bed_positions_case{case}.png",
            caption="report/positions.rst",
            category="Nylon bed",
        ),
        gif=report(
            "results/figures/bed_positions_case{case}.gif",
            caption="report/positions.rst",
            category="Nylon bed",
        ),
    log:
        "logs/figures/positions_case{case}.log",
    script:
        "scripts/bed_figures.py"


rule fig4_8:
    input:
        vectors_inputs,
    output:
        png=report(
            "results/figures/fig4_8_velocity_vectors.png",
            caption="report/fig4_8.rst",
            category="Nylon bed",
        ),
        csv="results/figures/fig4_8_velocity_vectors.csv",
    log:
        "logs/figures/fig4_8.log",
    script:
        "scripts/bed_figures.py"


rule fig4_12:
    input:
        regions_inputs,
    output:
        png=report(
            "results/figures/fig4_12_regions.png",
            caption="report/fig4_12.rst",
            category="Nylon bed",
        ),
        csv=report(
            "results/tables/regions.csv",
            caption="report/regions_table.rst",
            category="Nylon bed",
        ),
    log:
        "logs/figures/fig4_12.log",
    script:
        "scripts/bed_figures.py"


rule fig4_11:
    input:
        unpack(steel_bed_inputs),
    output:
        png=report(
            "results/figures/fig4_11_steel_bed.png",
            caption="report/fig4_11.rst",
            category="Steel bed and bottom",
        ),
        csv="results/figures/fig4_11_steel_bed.csv",
        table=report(
            "results/tables/steel_bed.csv",
            caption="report/steel_bed_table.rst",
            category="Steel bed and bottom",
        ),
    log:
        "logs/figures/fig4_11.log",
    script:
        "scripts/bed_figures.py"


rule fig3_18d:
    input:
        bare_bottom_inputs,
    output:
        png=report(
            "results/figures/fig3_18d_bare_bottom.png",
            caption="report/fig3_18d.rst",
            category="Steel bed and bottom",
        ),
        csv="results/figures/fig3_18d_bare_bottom.csv",
    log:
        "logs/figures/fig3_18d.log",
    script:
        "scripts/bed_figures.py"


rule compliant_bottom:
    input:
        unpack(compliant_bottom_inputs),
    output:
        png=report(
            "results/figures/compliant_bottom.png",
            caption="report/compliant_bottom.rst",
            category="Steel bed and bottom",
        ),
        csv="results/figures/compliant_bottom.csv",
    log:
        "logs/figures/compliant_bottom.log",
    script:
        "scripts/bed_figures.py"


rule bed3d:
    input:
        bed3d_inputs,
    output:
        png=report(
            "results/figures/bed3d.png",
            caption="report/bed3d.rst",
            category="Beds in three dimensions",
        ),
    log:
        "logs/figures/bed3d.log",
    script:
        "scripts/bed_figures.py"


rule paraview:
    input:
        "results/sequences/{law}/{bed}/{incident}/case{case}/v{v}/{seq}/summary.json",
    output:
        directory("results/paraview/{law}/{bed}/{incident}/case{case}/v{v}/{seq}"),
    log:
        "logs/paraview/{law}/{bed}/{incident}/case{case}/v{v}/{seq}.log",
    script:
        "scripts/paraview.py"
