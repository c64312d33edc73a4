# Single collisions, each a simulation job and an analysis job:
#   results/collisions/{law}/{kind}/{a}-{b}/v{v}/run/run.json     the run (dump.collision.gz, log)
#   results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json     its summary (and timeseries.csv)
# (kind: sphere-sphere or sphere-wall). The simulation's inputs are only what changes the run
# (engine, liggghts_inputs/, the config entries it reads); the analysis reads the run directory.


rule collision_run:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=collision_calibration,
    output:
        record="results/collisions/{law}/{kind}/{a}-{b}/v{v}/run/run.json",
    params:
        definition=collision_definition,
    log:
        "logs/collisions/{law}/{kind}/{a}-{b}/v{v}.run.log",
    run:
        w = wildcards
        col = SETTINGS.collision(w.law, w.kind, w.a, w.b, w.v)
        log_path = job_log(log[0], f"collision {w.law}/{w.kind}/{w.a}-{w.b}/v{w.v}")
        simulate_collision(col, Path(output.record).parent, job_log=log_path)


rule collision:
    input:
        record="results/collisions/{law}/{kind}/{a}-{b}/v{v}/run/run.json",
        sources=SUMMARY_SOURCES,
    output:
        summary="results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json",
        series="results/collisions/{law}/{kind}/{a}-{b}/v{v}/timeseries.csv",
    localrule: True
    log:
        "logs/collisions/{law}/{kind}/{a}-{b}/v{v}.log",
    run:
        w = wildcards
        col = SETTINGS.collision(w.law, w.kind, w.a, w.b, w.v, resolve=False)
        s = summarise_collision(col, Path(input.record).parent)
        job_log(log[0], f"contact time {s['contact_time_s']} s, restitution {s['restitution']}, energy closure "
                        f"{s['energy']['closure_rel']}, engine failure: {s.get('engine_failure', 'none')}")
