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


# The sources a run or a summary depends on (rules/common.smk RUN_SOURCES, SUMMARY_SOURCES), each
# as one stamp: its sha256 per file. Rewritten whenever a source is newer, so every job downstream
# reruns, as it would with the files themselves as inputs.
rule sources_stamp:
    input:
        lambda w: RUN_SOURCES if w.what == "run" else SUMMARY_SOURCES,
    output:
        "results/.sources/{what}.json",
    wildcard_constraints:
        what="run|summary",
    localrule: True
    run:
        import hashlib

        stamp = {
            str(Path(p).relative_to(workflow.basedir)): hashlib.sha256(Path(p).read_bytes()).hexdigest()
            for p in input
        }
        Path(output[0]).write_text(json.dumps(stamp, indent=1, sort_keys=True) + "\n")
