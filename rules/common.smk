# Helpers shared by the rules files; the checked configuration and the target lists.
import sys

sys.path.insert(0, workflow.basedir)

from postprocess.config import (  # noqa: E402
    KINDS,
    Settings,
    collision_path,
    impact_path,
    sequence_path,
)
from postprocess.engine import ENGINE  # noqa: E402

# physical checks of the configuration (materials, speeds, time step) before any run
SETTINGS = Settings(config, where="config/config.yaml")

MATERIAL_NAME = "[A-Za-z][A-Za-z0-9_]*"
BED_NAME = "[A-Za-z][A-Za-z0-9_]*-[0-9]+x1x[0-9]+"
SPEED = "[0-9]+(\\.[0-9]+)?"


def collision_label(wildcards):
    """Checks the collision a target names (unknown law or material, bad speed) and labels it."""
    col = SETTINGS.collision(wildcards.law, wildcards.kind, wildcards.a, wildcards.b, wildcards.v)
    return f"{col.law} {col.pair.label} at {col.v} m/s, dt = {col.dt:.3e} s"


def settling_label(wildcards):
    """Checks the bed a target names (material, size) and labels it."""
    st = SETTINGS.settling(wildcards.law, wildcards.bed)
    return f"{st.law} {st.bed.label} ({st.bed.n_particles} particles)"


def impact_label(wildcards):
    """Checks the impact a target names (case, speed, bed width) and labels it."""
    imp = SETTINGS.impact(wildcards.law, wildcards.bed, wildcards.case, wildcards.v,
                          sequence=getattr(wildcards, "seq", None))
    return f"{imp.settling.law} {imp.settling.bed.label} case {imp.case} at {imp.v} m/s, dt = {imp.dt:.3e} s"


def impact_targets(layers_list, cases=None, speeds=None):
    imp = config["impacts"]
    return [impact_path(law, SETTINGS.bed_label(n), c, v) for law in config["beds"]["laws"]
            for n in layers_list for c in (cases or imp["cases"]) for v in (speeds or imp["speeds"])]


def fig4_9_inputs(wildcards):
    return impact_targets([9])


def fig4_10_inputs(wildcards):
    return impact_targets([n for n in config["beds"]["layers"] if n != 9])


def ratio_table_inputs(wildcards):
    return impact_targets(config["beds"]["layers"])


def positions_inputs(wildcards):
    f = config["figures"]["positions"]
    law = config["beds"]["laws"][0]
    return sequence_path(law, SETTINGS.bed_label(f["layers"]), int(wildcards.case), f["v"], "positions")


def vectors_inputs(wildcards):
    f = config["figures"]["vectors"]
    law = config["beds"]["laws"][0]
    return sequence_path(law, SETTINGS.bed_label(f["layers"]), f["case"], f["v"], "vectors")


def regions_inputs(wildcards):
    f = config["figures"]["regions"]
    law = config["beds"]["laws"][0]
    runs = [(9, v) for v in f["speeds_9_layers"]] + [(n, f["layers_at"]["v"]) for n in f["layers_at"]["layers"]]
    return [sequence_path(law, SETTINGS.bed_label(n), f["case"], v, "at8ms") for n, v in runs]


def collision_targets(pairs, speeds, kind="sphere-sphere"):
    return [collision_path(law, kind, p, v) for law in config["laws"] for p in pairs for v in speeds]


def fig4_1_inputs(wildcards):
    c = config["collisions"]
    return collision_targets(c["contact_time_pairs"], c["speeds"])


def restitution_inputs(wildcards):
    c = config["collisions"]
    return collision_targets(c["restitution_pairs"], c["restitution_speeds"])


def energy_inputs(wildcards):
    c = config["collisions"]
    return [collision_path("gaebler", "sphere-sphere", c["energy_pair"], v) for v in c["energy_speeds"]]


def all_figures():
    names = ["fig4_1_contact_time", "fig4_4_force_overlap", "fig4_5_energies", "restitution_vs_speed",
             "fig4_9_velocity_ratio_9_layers", "fig4_10_velocity_ratio_7_5_layers"]
    cases = config["figures"]["positions"]["cases"]
    return ([f"results/figures/{n}.png" for n in names + ["fig4_8_velocity_vectors", "fig4_12_regions"]]
            + [f"results/figures/bed_positions_case{c}.{ext}" for c in cases for ext in ("png", "gif")]
            + ["results/tables/velocity_ratio_vs_thesis.csv", "results/tables/regions.csv"])
