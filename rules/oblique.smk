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
    return [
        oblique_path(law, kind, pair, o["v"], th)
        for law in o["laws"]
        for kind, pairs in o["pairs"].items()
        for pair in pairs
        for th in o["angles"]
    ]


rule oblique_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        calibration=oblique_calibration,
    output:
        record="results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/run/run.json",
    log:
        "logs/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}.run.log",
    params:
        definition=digested(oblique_definition),
    run:
        w = wildcards
        col = SETTINGS.oblique(w.law, w.kind, w.a, w.b, w.v, w.theta)
        log_path = job_log(log[0], f"oblique collision {w.law}/{w.kind}/{w.a}-{w.b}/v{w.v}/theta{w.theta}")
        simulate_collision(col, Path(output.record).parent, job_log=log_path)


rule oblique:
    input:
        record="results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/run/run.json",
        sources=[SUMMARY_STAMP, str(Path(workflow.basedir, "postprocess", "oblique.py"))],
    output:
        summary="results/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}/summary.json",
    log:
        "logs/oblique/{law}/{kind}/{a}-{b}/v{v}/theta{theta}.log",
    localrule: True
    run:
        w = wildcards
        col = SETTINGS.oblique(w.law, w.kind, w.a, w.b, w.v, w.theta, resolve=False)
        s = summarise_oblique(col, float(w.theta), Path(input.record).parent)
        job_log(
            log[0],
            f"e_n {s['normal_restitution']}, e_t {s['tangential_restitution']} (theory "
            f"{s['theory']['e_t']}), rebound angle {s['rebound_angle_deg']} deg",
        )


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


# The sweep's angles of one pair and law as one engine job and one analysis job (common.smk
# ensembles); any other oblique target runs alone (rules above).
for _name, _members in ensembles(oblique_inputs(None), OBLIQUE_TARGET, ("law", "kind", "a", "b")).items():

    rule:
        name:
            f"oblique_run__{_name}"
        input:
            engine=ENGINE,
            sources=RUN_STAMP,
            calibration=sorted({t for _, w in _members for t in oblique_calibration(w)}),
        output:
            records=[run_record_path(p) for p, _ in _members],
        log:
            f"logs/oblique/{_name}.run.log",
        params:
            members=[vars(w) for _, w in _members],
            definition=lambda _w, d=digest(json.dumps([oblique_definition(w) for _, w in _members])): d,
        run:
            log_path = job_log(log[0], f"{len(params.members)} oblique collisions")
            for w, record in zip(params.members, output.records):
                col = SETTINGS.oblique(w["law"], w["kind"], w["a"], w["b"], w["v"], w["theta"])
                simulate_collision(col, Path(record).parent, job_log=log_path)

    rule:
        name:
            f"oblique__{_name}"
        input:
            records=[run_record_path(p) for p, _ in _members],
            sources=[SUMMARY_STAMP, str(Path(workflow.basedir, "postprocess", "oblique.py"))],
        output:
            summaries=[p for p, _ in _members],
        log:
            f"logs/oblique/{_name}.log",
        localrule: True
        params:
            members=[vars(w) for _, w in _members],
        run:
            lines = []
            for w, record in zip(params.members, input.records):
                col = SETTINGS.oblique(w["law"], w["kind"], w["a"], w["b"], w["v"], w["theta"], resolve=False)
                s = summarise_oblique(col, float(w["theta"]), Path(record).parent)
                lines.append(
                    f"theta {w['theta']}: e_n {s['normal_restitution']}, e_t {s['tangential_restitution']}"
                )
            job_log(log[0], "\n".join(lines))

    workflow.ruleorder(f"oblique_run__{_name}", "oblique_run")
    workflow.ruleorder(f"oblique__{_name}", "oblique")
