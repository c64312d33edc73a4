# Oblique single collisions (friction in an impact, against rigid-body theory: postprocess/oblique.py):
#   results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/run/run.json   the run
#   results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/summary.json   e_n, e_t, rebound angle, spin
#   results/tables/oblique.csv, results/figures/oblique.png               the sweep of config oblique
# theta: the angle between the incident velocity and the contact normal [deg]; spin and friction
# (tangential) as configured.


def oblique_definition(wildcards):
    w = wildcards
    col = SETTINGS.oblique(w.law, w.kind, w.a, w.b, w.v, w.theta, resolve=False)
    return json.dumps(col.parameters(), sort_keys=True)


def oblique_calibration(wildcards):
    w = wildcards
    col = SETTINGS.oblique(w.law, w.kind, w.a, w.b, w.v, w.theta, resolve=False)
    return SETTINGS.calibration_targets(col.law, col.types(), SETTINGS.PAIRS[w.kind])


def oblique_inputs(wildcards):
    o = config["oblique"]
    return [oblique_path(law, kind, pair, o["v"], th) for law in o["laws"] for kind, pairs in o["pairs"].items()
            for pair in pairs for th in o["angles"]]


rule oblique_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=oblique_calibration,
    output:
        record="results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/run/run.json",
    params:
        definition=oblique_definition,
    log:
        "logs/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}.run.log",
    run:
        w = wildcards
        col = SETTINGS.oblique(w.law, w.kind, w.a, w.b, w.v, w.theta)
        log_path = job_log(log[0], f"oblique collision {w.law}/{w.kind}/{w.a}-{w.b}/v{w.v}/theta{w.theta}")
        simulate_collision(col, Path(output.record).parent, job_log=log_path)


rule oblique:
    input:
        record="results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/run/run.json",
        sources=SUMMARY_SOURCES + [str(Path(workflow.basedir, "postprocess", "oblique.py"))],
    output:
        summary="results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/summary.json",
    localrule: True
    log:
        "logs/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}.log",
    run:
        w = wildcards
        col = SETTINGS.oblique(w.law, w.kind, w.a, w.b, w.v, w.theta, resolve=False)
        s = summarise_oblique(col, float(w.theta), Path(input.record).parent)
        job_log(log[0], f"e_n {s['normal_restitution']}, e_t {s['tangential_restitution']} (theory "
                        f"{s['theory']['e_t']}), rebound angle {s['rebound_angle_deg']} deg")


rule oblique_figure:
    input:
        oblique_inputs,
    output:
        csv=report("results/tables/oblique.csv", caption="report/oblique.rst", category="Single collisions"),
        png=report("results/figures/oblique.png", caption="report/oblique.rst", category="Single collisions"),
    log:
        "logs/oblique/figure.log",
    script:
        "scripts/oblique.py"
