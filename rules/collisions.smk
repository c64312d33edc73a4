# Single collisions: results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json
# (kind: sphere-sphere or sphere-wall), each beside its dump, time series and LIGGGHTS log.


rule collision:
    input:
        engine=ENGINE,
        sources=RUN_SOURCES,
        calibration=collision_calibration,
    output:
        summary="results/collisions/{law}/{kind}/{a}-{b}/v{v}/summary.json",
    params:
        definition=collision_definition,
    log:
        "logs/collisions/{law}/{kind}/{a}-{b}/v{v}.log",
    script:
        "scripts/run_collision.py"
