"""How a bed and an impact on it are measured: the summaries of their dumps.

Settled bed (:func:`summarise_settling`, a run of ``liggghts_inputs.runs.impact.simulate_settling``):
the residual kinetic energy, the largest contact overlap against the law's elastic limit (a
settled bed must carry no plastic deformation), the wall contacts, and whether impacts ran on it.

Impact (:func:`summarise_impact`): the rebound velocity is the incident's vertical velocity right
after the last separation, v_z(t_end) + g (t_end - t_sep) (free flight under gravity in between);
the velocity ratio is that over the impact speed. Config ``impacts.rebound`` may define it after
the first separation instead, or as the speed |v|; every definition is in the summary's ``ratios``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from liggghts_inputs.beds import CASE_ANGLE_DEG
from liggghts_inputs.engine.launch import read_record
from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair
from liggghts_inputs.runs.impact import CONTACT_FORCE_FRACTION, GRAVITY, Impact, Settling

from .dump import dump_file, read_dump, read_local_dump
from .summary import from_record, write_json


def summarise_settling(s: Settling, run_dir: Path, dest: Path | None = None) -> dict:
    """Summarise the settled bed in ``run_dir`` into ``dest``/summary.json (default: its parent)."""
    run_dir = Path(run_dir)
    dest = Path(dest) if dest is not None else run_dir.parent
    record = read_record(run_dir)
    eng = record["engine"]
    # in.bed_settle dumps: ids [1-3], the law's first three history values [4-6] (gaebler: delta_max,
    # delta_p, R_c), the overlap (last; its column follows the law's history, overlap_column)
    contacts = read_local_dump(dump_file(run_dir, "dump.contacts"))
    pair = Pair(s.bed.material, s.bed.material)
    d_el = theory.elastic_limit_overlap(pair)
    overlaps = contacts[[c for c in contacts.columns if c != "step"][6]].to_numpy()
    hist_max = contacts["c_contacts[4]"].to_numpy()
    yielded = int(np.sum(contacts["c_contacts[6]"].to_numpy() > 0)) if s.law == "gaebler" else 0
    traj = read_dump(dump_file(run_dir, "dump.settled"))
    y_max = float(np.max(np.abs(traj["y"][0])))
    walls = wall_contacts(s, run_dir, traj)
    summary = {
        "bed": s.bed.label,
        "law": s.law,
        "particles": s.bed.n_particles,
        "layers": s.bed.layers,
        "width_particles": s.bed.width,
        "depth_particles": s.bed.depth,
        "container": s.bed.container,
        "container_width_m": s.bed.container_width,
        "container_depth_m": s.bed.container_depth,
        "kinetic_energy_J": eng["kinetic_energy_J"],
        # the damped stage's length (shorter than t_settle when it ends at rest: until_rest)
        "damped_s": eng["damped_s"],
        "contacts": int(len(contacts)),
        "max_overlap_m": float(overlaps.max()) if len(overlaps) else 0.0,
        "max_history_overlap_m": float(hist_max.max()) if (len(hist_max) and s.law == "gaebler") else None,
        "elastic_limit_overlap_m": d_el,
        "yielded_contacts": yielded,
        **walls,
        "max_abs_y_m": y_max,
        # the launcher's decision (impacts run on the bed only if it holds)
        "valid": eng["valid"],
        "valid_definition": eng["valid_definition"],
    }
    write_json(dest / "summary.json", from_record(summary, record, run_dir))
    return summary


def wall_contacts(s: Settling, out: Path, traj) -> dict:
    """The settled bed's particle-wall contacts: overlaps from the geometry of every wall of the
    container (:meth:`Bed.walls`: the bottom, side walls, front and back), each against its own
    pair's elastic limit (the perspex bottom and walls yield before nylon: sigma_y 76 against
    86 MPa), and, for the thesis law, the largest delta_max and the number of yielded contacts
    (R_c > 0) in the walls' own histories (dump.walls). ``traj``: the settled bed (dump.settled)."""
    bed_atoms = traj["type"][0] == 1
    centres = np.column_stack([traj[c][0][bed_atoms] for c in ("x", "y", "z")])
    r = traj["radius"][0][bed_atoms]
    walls = {
        w.name: (w.overlap(centres, r), s.bed.bottom_material if w.name == "bottom" else s.bed.wall)
        for w in s.bed.walls()
    }
    result = {
        "wall_contacts": 0,
        "max_wall_overlap_fraction": 0.0,
        "yielded_wall_contacts": 0,
        "max_wall_history_overlap_fraction": None,
    }
    hist = read_dump(dump_file(out, "dump.walls")) if s.law == "gaebler" else None
    for name, (overlap, material) in walls.items():
        d_el = theory.elastic_limit_overlap(Pair(s.bed.material, material, wall=True))
        touching = overlap > 0
        result["wall_contacts"] += int(touching.sum())
        if touching.any():
            result["max_wall_overlap_fraction"] = max(
                result["max_wall_overlap_fraction"], float(overlap[touching].max() / d_el)
            )
        if hist is not None:
            dmax = hist[f"f_history_{name}[1]"][0]
            result["yielded_wall_contacts"] += int(np.sum(hist[f"f_history_{name}[3]"][0] > 0))
            frac = float(dmax.max() / d_el) if len(dmax) else 0.0
            prev = result["max_wall_history_overlap_fraction"] or 0.0
            result["max_wall_history_overlap_fraction"] = max(prev, frac)
    return result


def summarise_impact(imp: Impact, run_dir: Path, dest: Path | None = None, bed_summary: Path | None = None) -> dict:
    """Summarise the impact run in ``run_dir`` into ``dest``/summary.json (default: its parent).
    A run the launcher did not start (collapsed bed) or that the engine did not finish gets a
    summary with every result None and the reason kept. ``bed_summary``: the settled bed's summary,
    whose checks (valid, yielded contacts, largest overlap) the impact's summary repeats."""
    run_dir = Path(run_dir)
    dest = Path(dest) if dest is not None else run_dir.parent
    record = read_record(run_dir)
    if record.get("not_run"):
        summary = failure_summary(imp, [record["not_run"]])
    elif record.get("engine_failure"):
        summary = failure_summary(imp, record["engine_failure"].splitlines()[-20:])
    else:
        try:
            summary = analyse(imp, run_dir)
        except NonFinite as err:
            summary = failure_summary(imp, [str(err)])
    var = record["variables"]
    if not record.get("not_run"):
        summary["start"] = {"x_m": float(var["x0"]), "y_m": float(var["y0"]), "z_m": float(var["z0"])}
    touch = record.get("first_touch")
    summary["first_touch"] = touch  # a poured bed's: the touched particle, where, and its angle
    summary["local_impact_angle_deg"] = (
        touch["alpha_deg"] if touch is not None else CASE_ANGLE_DEG.get(imp.case) if not imp.poured else None
    )
    bed = record["settled_bed"]
    summary["settled_bed"] = bed["kinetic_energy_J"]
    summary["settled_bed_ratio_to_incident"] = summary["settled_bed"] / summary["incident_kinetic_energy_J"]
    if bed_summary is not None:
        b = json.loads(Path(bed_summary).read_text())
        summary["settled_bed_checks"] = {
            k: b[k]
            for k in ("valid", "yielded_contacts", "max_overlap_m", "elastic_limit_overlap_m", "yielded_wall_contacts")
        }
    write_json(dest / "summary.json", from_record(summary, record, run_dir))
    return summary


#: what the velocity ratio is, by config impacts.rebound (separation_component)
REBOUND_DEFINITIONS = {
    "last_vertical": "vertical: v_z right after the last separation / impact speed",
    "last_speed": "speed: |v| right after the last separation / impact speed",
    "first_vertical": "vertical: v_z right after the first separation / impact speed",
    "first_speed": "speed: |v| right after the first separation / impact speed",
}


class NonFinite(RuntimeError):
    """The engine finished, but its dump holds NaN or inf (seen with LIGGGHTS's thornton_ning)."""


def contact_intervals(t: np.ndarray, touching: np.ndarray) -> list[tuple[float, float]]:
    """(start, end) times of the runs of True in ``touching``; end is the first free frame."""
    out = []
    edges = np.diff(touching.astype(int))
    starts = list(np.nonzero(edges == 1)[0] + 1)
    ends = list(np.nonzero(edges == -1)[0] + 1)
    if touching[0]:
        starts.insert(0, 0)
    for i, a in enumerate(starts):
        b = ends[i] if i < len(ends) else None
        out.append((float(t[a]), float(t[b]) if b is not None else None))
    return out


def failure_summary(imp: Impact, log_tail: list[str]) -> dict:
    """The summary of an impact the engine did not finish: every result None, the reason kept."""
    s = imp.settling
    return {
        "law": s.law,
        "bed": s.bed.label,
        "layers": s.bed.layers,
        "case": imp.case,
        "v_mps": imp.v,
        "incident": imp.projectile.name,
        "velocity_ratio": None,
        "rebound_velocity_mps": None,
        "speed_ratio": None,
        "rebound_speed_mps": None,
        "ratios": None,
        "rebound_resolved": False,
        "first_contact_s": None,
        "last_separation_s": None,
        "contacts": [],
        "n_contacts": 0,
        "incident_kinetic_energy_J": 0.5 * imp.projectile.mass * imp.v**2,
        "bed_kinetic_energy_end_J": None,
        "bed_kinetic_energy_ratio": None,
        "energy": {
            "incident_in_J": 0.5 * imp.projectile.mass * imp.v**2,
            "incident_out_J": None,
            "bed_kinetic_end_J": None,
            "remainder_J": None,
        },
        "incident_lateral_velocity_mps": None,
        "t_end_s": None,
        "dt_s": imp.dt,
        "engine_failure": "\n".join(log_tail),
    }


def printed_bed_energy(out: Path) -> float:
    """The bed's kinetic energy at the end of the run [J], translational and rotational, as the deck
    printed it (``impact.txt``: LIGGGHTS's ``compute ke`` and ``erotate/sphere`` of the bed's atoms, type 1,
    summed over every atom as the engine holds it); the thesis's impacts keep no final state of the bed."""
    words = read_record(out)["printed"]["impact.txt"].split()
    return float(words[words.index("ke_bed") + 1]) + float(words[words.index("rke_bed") + 1])


# long: an impact summary's fields in the order the summary lists them, each from the dump's incident and
#   contacts
def analyse(imp: Impact, out: Path) -> dict:
    s = imp.settling
    inc = read_dump(dump_file(out, "dump.incident"))
    if not all(np.all(np.isfinite(inc[c])) for c in ("x", "z", "vx", "vz", "fx", "fz")):
        raise NonFinite(f"{out}: non-finite values (NaN) in the incident particle's dump")
    t = (inc.steps - inc.steps[0]) * imp.dt
    m = inc["mass"][0, 0]
    g = s.gravity  # none for a touching lattice (Settling.preparation)
    fc = inc.vector("f")[:, 0] - np.array([0.0, 0.0, -g * m])
    touching = np.linalg.norm(fc, axis=1) > CONTACT_FORCE_FRACTION * m * GRAVITY
    intervals = contact_intervals(t, touching)
    vz = inc["vz"][:, 0]
    if not intervals:
        raise RuntimeError(f"{out}: the incident particle never touched the bed")
    t_sep = intervals[-1][1]
    free = t_sep is not None and (t[-1] - t_sep) >= imp.t_free - 1e-12
    v_rebound = float(vz[-1] + g * (t[-1] - t_sep)) if t_sep is not None else None
    ke_bed = printed_bed_energy(out)
    ke_inc = 0.5 * m * imp.v**2
    # free flight: the horizontal components stay as they left the bed, v_z gains g (t - t_sep)
    v_lateral = float(np.hypot(inc["vx"][-1, 0], inc["vy"][-1, 0]))
    rebound_speed = float(np.hypot(v_rebound, v_lateral)) if t_sep is not None else None
    ke_out = 0.5 * m * rebound_speed**2 if free else None
    # the rebound right after the first separation (the first free frame: every change of contact state is in the dump)
    t_first = intervals[0][1]
    i_first = int(np.searchsorted(t, t_first)) if t_first is not None else None
    v_first = float(vz[i_first]) if i_first is not None else None
    speed_first = (
        float(np.linalg.norm([inc["vx"][i_first, 0], inc["vy"][i_first, 0], vz[i_first]]))
        if i_first is not None
        else None
    )
    ratios = {
        "last_vertical": v_rebound,
        "last_speed": rebound_speed,
        "first_vertical": v_first,
        "first_speed": speed_first,
    }
    ratios = {k: (u / imp.v if (free and u is not None) else None) for k, u in ratios.items()}
    definition = "_".join(imp.rebound)
    return {
        "law": s.law,
        "bed": s.bed.label,
        "layers": s.bed.layers,
        "case": imp.case,
        "v_mps": imp.v,
        "incident": imp.projectile.name,
        # the ratio the figures draw: the vertical rebound velocity over the (vertical) impact
        # speed; the thesis says "rebound velocity divided by the incident velocity" (§4.2.2)
        # (config impacts.rebound: after the last separation, vertical, unless it says otherwise)
        "velocity_ratio": ratios[definition],
        "velocity_ratio_definition": REBOUND_DEFINITIONS[definition],
        "ratios": ratios,  # every definition (REBOUND_DEFINITIONS)
        "rebound_velocity_mps": v_rebound if free else None,
        # the same with the full rebound speed |v| (vertical and sideways motion)
        "speed_ratio": (rebound_speed / imp.v) if free else None,
        "rebound_speed_mps": rebound_speed if free else None,
        "rebound_resolved": bool(free),
        "first_contact_s": intervals[0][0],
        "last_separation_s": t_sep,
        "contacts": [{"start_s": a, "end_s": b} for a, b in intervals],
        "n_contacts": len(intervals),
        "incident_kinetic_energy_J": ke_inc,
        "bed_kinetic_energy_end_J": ke_bed,
        "bed_kinetic_energy_ratio": ke_bed / ke_inc,
        "energy": {  # the incident's balance against the bed [J]; the remainder is stored
            "incident_in_J": ke_inc,  # (elastic, gravitational) or dissipated (plastic, friction, adhesion)
            "incident_out_J": ke_out,
            "bed_kinetic_end_J": ke_bed,
            "remainder_J": (ke_inc - ke_out - ke_bed) if free else None,
        },
        "incident_lateral_velocity_mps": float(inc["vx"][-1, 0]),
        "t_end_s": float(t[-1]),
        "dt_s": imp.dt,
    }
