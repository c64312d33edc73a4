# Helpers shared by the rules files; the checked configuration and the target lists.
import sys

sys.path.insert(0, workflow.basedir)

from postprocess.config import KINDS, Settings, collision_path  # noqa: E402
from postprocess.engine import ENGINE  # noqa: E402

# physical checks of the configuration (materials, speeds, time step) before any run
SETTINGS = Settings(config, where="config/config.yaml")

MATERIAL_NAME = "[A-Za-z][A-Za-z0-9_]*"
SPEED = "[0-9]+(\\.[0-9]+)?"


def collision_label(wildcards):
    """Checks the collision a target names (unknown law or material, bad speed) and labels it."""
    col = SETTINGS.collision(wildcards.law, wildcards.kind, wildcards.a, wildcards.b, wildcards.v)
    return f"{col.law} {col.pair.label} at {col.v} m/s, dt = {col.dt:.3e} s"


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
    names = ["fig4_1_contact_time", "fig4_4_force_overlap", "fig4_5_energies", "restitution_vs_speed"]
    return [f"results/figures/{n}.png" for n in names]
