# The bed-history study (liggghts_inputs/studies/history.py; `make history`; docs/fouling.md, "Beds
# with a history"): its entries are fouling variants (rules/fouling.smk runs their beds and impacts);
# these rules read them.
from liggghts_inputs.studies import history


def fouling_history_inputs(wildcards):
    return {
        **{f"outcomes/{v}": p for v, p in history.outcomes(FOULING).items()},
        **{f"beds/{v}": p for v, p in history.beds(FOULING).items()},
    }


def fouling_history_beds_inputs(wildcards):
    return history.beds(FOULING)


rule fouling_history:
    input:
        unpack(fouling_history_inputs),
    output:
        csv="results/tables/fouling_history.csv",
        png=report(
            "results/figures/fouling_history.png", caption="report/fouling_history.rst", category="Fouling layer"
        ),
    log:
        "logs/figures/fouling_history.log",
    localrule: True
    params:
        labels=history.labels(FOULING),
        stresses=history.stresses(FOULING),
        speeds=history.speeds(FOULING),
    run:
        import pandas as pd

        frames = {k.split("/", 1)[1]: pd.read_csv(p) for k, p in input.items() if k.startswith("outcomes/")}
        beds = {
            k.split("/", 1)[1]: json.loads(Path(p).read_text()) for k, p in input.items() if k.startswith("beds/")
        }
        table = fouling_analysis.history_table(frames, beds, params.labels, params.stresses, params.speeds)
        table.to_csv(output.csv, index=False)
        with DRAWING:
            fouling_figures.plot_mechanisms(table, output.png)
        job_log(log[0], f"{len(table)} rows")


rule fouling_history_beds:
    input:
        unpack(fouling_history_beds_inputs),
    output:
        csv="results/tables/fouling_history_beds.csv",
        png=report(
            "results/figures/fouling_history_beds.png", caption="report/fouling_history.rst", category="Fouling layer"
        ),
    log:
        "logs/figures/fouling_history_beds.log",
    localrule: True
    params:
        labels=history.labels(FOULING),
        stresses=history.stresses(FOULING),
    run:
        beds = {v: json.loads(Path(p).read_text()) for v, p in input.items()}
        table = fouling_analysis.history_beds(beds, params.labels, params.stresses)
        Path(output.csv).parent.mkdir(parents=True, exist_ok=True)
        table.to_csv(output.csv, index=False)
        with DRAWING:
            fouling_figures.plot_history_beds(table, beds, output.png)
        job_log(log[0], "; ".join(f"{r.entry}: {r.yielded_share} yielded" for r in table.itertuples()))


rule fouling_plane:
    input:
        unpack(lambda wildcards: history.plane_outcomes(FOULING)),
    output:
        csv="results/tables/fouling_plane.csv",
        png=report("results/figures/fouling_plane.png", caption="report/fouling_plane.rst", category="Fouling layer"),
    log:
        "logs/figures/fouling_plane.log",
    localrule: True
    params:
        points=history.plane_points(FOULING),
        level=(history.config(FOULING).get("plane") or {}).get("level", 0.1),
    run:
        import pandas as pd

        frames = {v: pd.read_csv(p) for v, p in input.items()}
        table = fouling_analysis.plane_table(frames, params.points, params.level)
        table.to_csv(output.csv, index=False)
        with DRAWING:
            fouling_figures.plot_plane(table, params.level, output.png)
        best = fouling_analysis.plane_fit(table, history.config(FOULING)["plane"]["calibrate"], params.level)
        job_log(log[0], f"{len(table)} rows; best on the calibration batch: {best.iloc[0].to_dict()}")
