# Single collisions, each a simulation job and an analysis job:
#   results/collisions/{law}/{kind}/{a}-{b}/v{v}/run/run.json     the run (dump.collision.gz, log)
#   results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json     its summary (and timeseries.csv.gz)
# (kind: sphere-sphere or sphere-wall). The simulation's inputs are only what changes the run
# (engine, liggghts_inputs/, the config entries it reads); the analysis reads the run directory.


rule collision_run:
    input:
        engine=ENGINE,
        sources=RUN_STAMP,
        calibration=collision_calibration,
    output:
        record="results/collisions/{law}/{kind}/{a}-{b}/v{v}/run/run.json",
    log:
        "logs/collisions/{law}/{kind}/{a}-{b}/v{v}.run.log",
    params:
        definition=digested(collision_definition),
    run:
        w = wildcards
        col = SETTINGS.collision(w.law, w.kind, w.a, w.b, w.v)
        log_path = job_log(log[0], f"collision {w.law}/{w.kind}/{w.a}-{w.b}/v{w.v}")
        simulate_collision(col, Path(output.record).parent, job_log=log_path)


rule collision:
    input:
        record="results/collisions/{law}/{kind}/{a}-{b}/v{v}/run/run.json",
        sources=SUMMARY_STAMP,
    output:
        summary="results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json",
        series="results/collisions/{law}/{kind}/{a}-{b}/v{v}/timeseries.csv.gz",
    log:
        "logs/collisions/{law}/{kind}/{a}-{b}/v{v}.log",
    localrule: True
    run:
        w = wildcards
        col = SETTINGS.collision(w.law, w.kind, w.a, w.b, w.v, resolve=False)
        s = summarise_collision(col, Path(input.record).parent)
        job_log(
            log[0],
            f"contact time {s['contact_time_s']} s, restitution {s['restitution']}, energy closure "
            f"{s['energy']['closure_rel']}, engine failure: {s.get('engine_failure', 'none')}",
        )


def collision_figure_targets():
    """Every collision summary the figures of `make figures` read."""
    none = SimpleNamespace()
    return (
        fig4_1_inputs(none)
        + restitution_inputs(none)
        + energy_inputs(none)
        + laws_restitution_inputs(none)
        + bare_bottom_inputs(none)
    )


# The figures' collisions of one pair and law, at every speed they need, as one engine job and one
# analysis job (common.smk ensembles); any other collision target runs alone (rules above).
for _name, _members in ensembles(collision_figure_targets(), COLLISION_TARGET, ("law", "kind", "a", "b")).items():

    rule:
        name:
            f"collisions_run__{_name}"
        input:
            engine=ENGINE,
            sources=RUN_STAMP,
            calibration=sorted({t for _, w in _members for t in collision_calibration(w)}),
        output:
            records=[run_record_path(p) for p, _ in _members],
        log:
            f"logs/collisions/{_name}.run.log",
        params:
            members=[vars(w) for _, w in _members],
            definition=lambda _w, d=digest(json.dumps([collision_definition(w) for _, w in _members])): d,
        run:
            log_path = job_log(log[0], f"{len(params.members)} collisions")
            for w, record in zip(params.members, output.records):
                col = SETTINGS.collision(w["law"], w["kind"], w["a"], w["b"], w["v"])
                simulate_collision(col, Path(record).parent, job_log=log_path)

    rule:
        name:
            f"collisions__{_name}"
        input:
            records=[run_record_path(p) for p, _ in _members],
            sources=SUMMARY_STAMP,
        output:
            summaries=[p for p, _ in _members],
            series=[str(Path(p).with_name("timeseries.csv.gz")) for p, _ in _members],
        log:
            f"logs/collisions/{_name}.log",
        localrule: True
        params:
            members=[vars(w) for _, w in _members],
        run:
            lines = []
            for w, record in zip(params.members, input.records):
                col = SETTINGS.collision(w["law"], w["kind"], w["a"], w["b"], w["v"], resolve=False)
                s = summarise_collision(col, Path(record).parent)
                lines.append(
                    f"v{w['v']}: contact time {s['contact_time_s']} s, restitution {s['restitution']}, "
                    f"engine failure: {s.get('engine_failure', 'none')}"
                )
            job_log(log[0], "\n".join(lines))

    workflow.ruleorder(f"collisions_run__{_name}", "collision_run")
    workflow.ruleorder(f"collisions__{_name}", "collision")
