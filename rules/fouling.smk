# The fouling study (thesis 3.1; liggghts_inputs/fouling.py plans its runs, postprocess/fouling.py
# classifies them): micron bronze incidents on a poured powdery bronze bed.
#   results/fouling/{fvariant}/beds/{fbed}/run/run.json, summary.json      the settled bed
#   results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/run/run.json   one impact
#   results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/summary.json   its classification
#   results/fouling/{fvariant}/outcomes.csv                                 every impact of the map
#   results/tables/fouling_*.csv, results/figures/fouling_*.png            the regime maps
# {fvariant} is `main` (config fouling) or a name of fouling.variants; {fbed} a name of fouling.beds.
from liggghts_inputs import fouling  # noqa: E402
from postprocess import fouling as fouling_analysis  # noqa: E402

# bad input in the fouling section (material, batch, speed, ensemble, bed width) stops here
FOULING = fouling.Study(config, where="config/config.yaml")


def fouling_study(wildcards):
    return FOULING.variant_study(wildcards.fvariant)


def fouling_ranks(wildcards):
    return fouling_study(wildcards).ranks(wildcards.fbed)


def fouling_launcher(wildcards):
    return config["mpi"]["launcher"] if fouling_ranks(wildcards) > 1 else ""


def fouling_settling_definition(wildcards):
    st = fouling_study(wildcards).settling(wildcards.fbed)
    return json.dumps({"parameters": st.parameters(), "ranks": fouling_ranks(wildcards)}, sort_keys=True)


def fouling_impact_plan(wildcards):
    return fouling_study(wildcards).impact(wildcards.batch, wildcards.v, wildcards.k, name=wildcards.fbed)


def fouling_impact_definition(wildcards):
    return json.dumps({"parameters": fouling_impact_plan(wildcards).parameters(),
                       "ranks": fouling_ranks(wildcards)}, sort_keys=True)


def fouling_outcome_inputs(wildcards):
    return fouling_study(wildcards).targets()


def fouling_variants_outcomes(wildcards):
    return {v: f"results/fouling/{v}/outcomes.csv" for v in FOULING.variants}


rule fouling_bed_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
    output:
        record="results/fouling/{fvariant}/beds/{fbed}/run/run.json",
    params:
        definition=fouling_settling_definition,
    threads: fouling_ranks
    resources:
        mpi=fouling_launcher,
        tasks=fouling_ranks,
        cpus_per_task=1,
    log:
        "logs/fouling/{fvariant}/beds/{fbed}.run.log",
    run:
        st = fouling_study(wildcards).settling(wildcards.fbed)
        log_path = job_log(log[0], f"fouling {wildcards.fvariant}: pouring and settling {wildcards.fbed} "
                                   f"({st.bed.label}) on {resources.tasks} rank(s)")
        simulate_settling(st, Path(output.record).parent, ranks=int(resources.tasks), launcher=resources.mpi,
                          job_log=log_path)


rule fouling_bed:
    input:
        record="results/fouling/{fvariant}/beds/{fbed}/run/run.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/fouling/{fvariant}/beds/{fbed}/summary.json",
    localrule: True
    log:
        "logs/fouling/{fvariant}/beds/{fbed}.log",
    run:
        st = fouling_study(wildcards).settling(wildcards.fbed)
        s = summarise_settling(st, Path(input.record).parent)
        s = fouling_analysis.add_connectivity(Path(output.summary), st.bed.period(), st.bed.d)
        job_log(log[0], f"kinetic energy {s['kinetic_energy_J']} J, {s['contacts']} contacts, "
                        f"{s['yielded_contacts']} yielded, {s['connected_fraction']:.3f} of the particles "
                        f"on the plate's cluster, solid fraction {s['solid_fraction']:.3f}, valid: {s['valid']}")


rule fouling_impact_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        bed="results/fouling/{fvariant}/beds/{fbed}/run/run.json",
    output:
        record="results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/run/run.json",
    params:
        definition=fouling_impact_definition,
    threads: fouling_ranks
    resources:
        mpi=fouling_launcher,
        tasks=fouling_ranks,
        cpus_per_task=1,
    log:
        "logs/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}.run.log",
    run:
        simulate_impact(fouling_impact_plan(wildcards), Path(input.bed).parent, Path(output.record).parent,
                        ranks=int(resources.tasks), launcher=resources.mpi,
                        job_log=job_log(log[0], f"fouling impact {dict(wildcards)} on {resources.tasks} rank(s)"))


rule fouling_impact:
    input:
        record="results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/run/run.json",
        bed="results/fouling/{fvariant}/beds/{fbed}/summary.json",
        sources=SUMMARY_SOURCES + [str(Path(workflow.basedir, "postprocess", "fouling.py"))],
    output:
        summary="results/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}/summary.json",
    localrule: True
    log:
        "logs/fouling/{fvariant}/impacts/{fbed}/{batch}/v{v}/k{k}.log",
    run:
        study = fouling_study(wildcards)
        s = fouling_analysis.summarise(fouling_impact_plan(wildcards), Path(input.record).parent,
                                       rise=study.f["classify"]["rise"], reach=study.classify_reach)
        job_log(log[0], f"{s['outcome']}, {s['removed']} removed")


rule fouling_outcomes:
    input:
        fouling_outcome_inputs,
    output:
        csv="results/fouling/{fvariant}/outcomes.csv",
    localrule: True
    log:
        "logs/fouling/{fvariant}/outcomes.log",
    run:
        df = fouling_analysis.collect(input)
        Path(output.csv).parent.mkdir(parents=True, exist_ok=True)
        df.to_csv(output.csv, index=False)
        job_log(log[0], f"{len(df)} impacts")


rule fouling_figures:
    input:
        unpack(fouling_variants_outcomes),
    output:
        regimes=report("results/figures/fouling_regimes.png", caption="report/fouling.rst", category="Fouling layer"),
        overview=report("results/figures/fouling_overview.png", caption="report/fouling.rst", category="Fouling layer"),
        regimes_csv="results/tables/fouling_regimes.csv",
        ranges_csv="results/tables/fouling_ranges.csv",
        energy_csv="results/tables/fouling_removal_energy.csv",
        variants_csv="results/tables/fouling_variants.csv",
        calibration_csv="results/tables/fouling_calibration.csv",
        sintered=report("results/figures/fouling_sintered.png", caption="report/fouling_sintered.rst",
                        category="Fouling layer"),
        sintered_csv="results/tables/fouling_sintered.csv",
    params:
        gammas={v: FOULING.variant_study(v).material.gamma for v in config["fouling"]["calibration"]["variants"]},
        calibration={k: v for k, v in config["fouling"]["calibration"].items() if k != "variants"},
        gamma=FOULING.material.gamma,
        sintered={v: FOULING.f["variants"][v].get("label", v) for v in FOULING.f["sintered_figure"]["variants"]},
    localrule: True
    log:
        "logs/figures/fouling.log",
    script:
        "scripts/fouling.py"


rule fouling_picture:
    input:
        csv="results/fouling/main/outcomes.csv",
    output:
        png=report("results/figures/fouling_removal.png", caption="report/fouling_removal.rst",
                   category="Fouling layer"),
    params:
        batch=config["fouling"]["picture"]["batch"],
        bed=config["fouling"]["bed"],
    localrule: True
    log:
        "logs/figures/fouling_removal.log",
    run:
        import pandas as pd
        df = pd.read_csv(input.csv)
        g = df[(df["batch"] == params.batch) & (df["removed"] > 0)]
        if len(g) == 0:
            raise ValueError(f"no impact of batch {params.batch} removed a particle: nothing to draw "
                             "(config fouling.picture.batch)")
        row = g[g["v_mps"] == g["v_mps"].max()].sort_values("member").iloc[0]
        v, k = float(row["v_mps"]), int(row["member"])
        base = Path(fouling.impact_path("main", params.bed, params.batch, v, k)).parent
        s = json.loads((base / "summary.json").read_text())
        fouling_analysis.render_removal(base / "run", s["removed_ids"], output.png,
                                        title=f"{s['incident_diameter_m'] * 1e6:.0f} um at {v:g} m/s: "
                                              f"{s['removed']} particles removed (red), {s['outcome']}")
        job_log(log[0], f"drew {base}")
