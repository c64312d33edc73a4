# The engine: LIGGGHTS 3.8.0 from Debian's source package with the thesis law
# (custom_contact/). build_engine.sh reuses a cached build when nothing changed.


rule engine:
    input:
        law=sorted(Path("custom_contact/src").glob("*.h")),
        whitelist="custom_contact/style_contact_model.whitelist",
        patches=sorted(Path("custom_contact/patches").glob("*.patch")),
    output:
        "build/bin/liggghts",
    log:
        "logs/engine.log",
    shell:
        "bash custom_contact/build_engine.sh > {log} 2>&1"
