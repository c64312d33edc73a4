# The deposition kernel (postprocess/kernel.py; docs/fouling.md, "The deposition kernel"): what a
# fouling model needs from a variant's regime map, read from its impacts (analysis only).
from postprocess import kernel as kernel_analysis

KERNEL = FOULING.f["kernel"]


def kernel_batches(fvariant):
    """Each mapped batch's sizes, as a draw of postprocess.kernel: the sieved batch's normal."""
    study = FOULING.variant_study(fvariant)
    return {b: {"normal": {"mean": study.batch(b).mean, "sd": study.batch(b).sd}} for b in study.map_batches}


rule fouling_kernel:
    input:
        outcomes="results/fouling/{fvariant}/outcomes.csv",
    output:
        csv="results/tables/fouling_kernel_{fvariant}.csv",
        fits="results/tables/fouling_kernel_{fvariant}.json",
        png=report(
            "results/figures/fouling_kernel_{fvariant}.png",
            caption="report/fouling_kernel.rst",
            category="Deposition kernel",
        ),
    log:
        "logs/figures/fouling_kernel_{fvariant}.log",
    localrule: True
    params:
        gamma=lambda w: FOULING.variant_study(w.fvariant).material.gamma,
        bootstrap=KERNEL["bootstrap"],
    run:
        import pandas as pd

        df = pd.read_csv(input.outcomes)
        table = kernel_analysis.kernel_table(df)
        table.to_csv(output.csv, index=False)
        fits = kernel_analysis.fit_kernel(df, params.gamma, n_boot=params.bootstrap)
        kernel_analysis.write_fit(fits, output.fits)
        with DRAWING:
            fouling_figures.plot_kernel(table, fits, output.png)
        job_log(log[0], f"{len(table)} rows; {len(fits['replicates'])} bootstrap fits")


rule fouling_flows:
    input:
        outcomes="results/fouling/{fvariant}/outcomes.csv",
    output:
        csv="results/tables/fouling_flows_{fvariant}.csv",
        sweep="results/tables/fouling_flows_sweep_{fvariant}.csv",
        png=report(
            "results/figures/fouling_flows_{fvariant}.png",
            caption="report/fouling_kernel.rst",
            category="Deposition kernel",
        ),
    log:
        "logs/figures/fouling_flows_{fvariant}.log",
    localrule: True
    params:
        rho=lambda w: FOULING.variant_study(w.fvariant).incident_material.rho,
        speeds=lambda w: FOULING.variant_study(w.fvariant).speeds,
        batches=lambda w: kernel_batches(w.fvariant),
        flows=KERNEL["flows"],
        bootstrap=KERNEL["bootstrap"],
        draws=KERNEL["draws"],
        spread=KERNEL["spread"],
    run:
        import numpy as np
        import pandas as pd

        df = pd.read_csv(input.outcomes)
        table = kernel_analysis.kernel_table(df)
        reps = kernel_analysis.replicates(df, params.bootstrap)
        rows = [
            {"flow": name, **kernel_analysis.flow(table, reps, f["speeds"], f["sizes"], params.rho, n=params.draws)}
            for name, f in params.flows.items()
        ]
        pd.DataFrame(rows).to_csv(output.csv, index=False)
        means = np.geomspace(min(params.speeds), max(params.speeds), 16)
        sweep = kernel_analysis.sweep(table, reps, params.batches, means, params.spread, params.rho)
        sweep.to_csv(output.sweep, index=False)
        with DRAWING:
            fouling_figures.plot_flows(sweep, fouling_analysis.EXPERIMENT_POWDERY, output.png)
        job_log(log[0], f"{len(rows)} flows; {len(sweep)} sweep points")
