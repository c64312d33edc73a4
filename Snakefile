# Bed dynamics due to a particle impact: DEM workflow (LIGGGHTS + the thesis contact law).
# Thin entry point in the snakemake-workflows layout: rules live in rules/*.smk,
# helpers in rules/common.smk, the configuration is checked by config/schema.yaml.
import os

from snakemake.utils import min_version, validate

min_version("9.0")


# the config in three parts, merged in this order (liggghts_inputs.config.CONFIG_PARTS): the thesis's
# study, the gap ledger, the fouling study; from the workflow's own directory, whatever --directory
# says, and a --configfile overlay (such as config/fouling_quick.yaml) merged over them
configfile: f"{workflow.basedir}/config/config.yaml"
configfile: f"{workflow.basedir}/config/ledger.yaml"
configfile: f"{workflow.basedir}/config/fouling.yaml"


validate(config, schema="config/schema.yaml")


include: "rules/common.smk"


wildcard_constraints:
    law="[A-Za-z_]+",
    kind="|".join(KINDS),
    a=MATERIAL_NAME,
    b=MATERIAL_NAME,
    v=TARGET_NUMBER,
    bed=BED_NAME,
    incident=MATERIAL_NAME,
    case=TARGET_NUMBER,
    seq="[A-Za-z0-9_]+",
    variant="|".join(friction.VARIANTS),
    spin=TARGET_NUMBER,
    entry="[A-Za-z][A-Za-z0-9_]*",
    theta=TARGET_NUMBER,
    fbed="[A-Za-z][A-Za-z0-9_]*",
    fvariant="[A-Za-z][A-Za-z0-9_]*",
    batch="[A-Za-z][A-Za-z0-9_]*",
    k="[0-9]+",
    step=TARGET_NUMBER,


# where this workflow's jobs record a disk that ran full, for the note of onerror (each workflow its
# own file: its jobs inherit the variable, a second workflow beside it sets its own)
os.environ.setdefault(scratch.DISK_FULL_RECORD, str(Path(".snakemake", f"disk-full-{os.getpid()}.txt").resolve()))


onstart:
    # scratch directories of runs killed by SIGKILL (they had no chance to clean up); a live run's,
    # of this workflow or another one beside it, is locked by its run and left alone
    for stale in scratch.sweep(Path("results")):
        print(f"removed the scratch directory of a killed run: {stale}")


onerror:
    # a full disk under results/ said once, plainly, with the path (the failed jobs' errors say it too)
    if note := scratch.full_disk_note(log, Path("results")):
        print(note, file=sys.stderr)
    Path(os.environ[scratch.DISK_FULL_RECORD]).unlink(missing_ok=True)


onsuccess:
    Path(os.environ[scratch.DISK_FULL_RECORD]).unlink(missing_ok=True)


include: "rules/engine.smk"
include: "rules/collisions.smk"
include: "rules/oblique.smk"
include: "rules/beds.smk"
include: "rules/figures.smk"
include: "rules/bed_figures.smk"
include: "rules/comparison.smk"
include: "rules/studies.smk"
include: "rules/ledger.smk"
include: "rules/fouling.smk"
include: "rules/history.smk"
include: "rules/kernel.smk"


# `make figures`: the thesis's own study, in minutes
rule all:
    input:
        thesis.targets(SETTINGS),


# `make studies`: the gap ledger and the fouling study at full resolution (an hour)
rule studies:
    input:
        ledger.targets() + fouling.targets(),


# `make mechanisms`: the mechanism study of the fouling study's powdery bed and its single contact (docs/fouling.md)
rule mechanisms:
    input:
        mechanisms.targets(),


# `make history`: the bed-history study, fouling beds whose contacts have already yielded (docs/fouling.md)
rule history:
    input:
        history.targets(FOULING),
