# The engine: LIGGGHTS 3.8.0 from Debian's source package with the thesis law
# (custom_contact/). build_engine.sh reuses a cached build when nothing changed.
# Paths are anchored at the workflow's directory, so `--directory` runs elsewhere
# share the one engine.


rule engine:
    input:
        law=sorted(Path(workflow.basedir, "custom_contact/src").glob("*.h")),
        whitelist=Path(workflow.basedir, "custom_contact/style_contact_model.whitelist"),
        patches=sorted(Path(workflow.basedir, "custom_contact/patches").glob("*.patch")),
    output:
        ENGINE,
    log:
        "logs/engine.log",
    params:
        script=Path(workflow.basedir, "custom_contact/build_engine.sh"),
    shell:
        "bash {params.script} > {log} 2>&1"
