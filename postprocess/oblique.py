"""Oblique single collisions: what friction does to a rebound, measured and against rigid-body theory.

A sphere hits a wall, or a free sphere at rest, with speed V at incidence angle theta (between its
velocity and the contact normal): normal speed v_n = V cos theta, tangential v_t = V sin theta
(``liggghts_inputs.config.Settings.oblique``). :func:`summarise` measures, from the collision's dump,
the normal restitution e_n = -v_n' / v_n and the tangential restitution e_t = v_t' / v_t of the
relative velocity of the centres, the rebound angle beta = atan(v_t' / v_n') from the normal, the
incident's spin after the impact and the contact time, and writes them with the theory beside them.

Theory (:func:`rigid_body`), Coulomb friction between rigid bodies (Brach; Maw, Barber & Fawcett
1976 in the rigid limit; Thornton 1997 eq 3-7): with the normal impulse J_n = m* (1 + e_n) v_n,
the tangential impulse is mu J_n while the contact slides. It slides throughout when

    v_t > k mu (1 + e_n) v_n,  k = 1 (spin off: the contact point moves with the centre),
                               k = 7/2 (spin on, solid spheres: 1/m* + R^2/I per body),

and then v_t' = v_t - mu (1 + e_n) v_n; otherwise the contact point stops and stays (no spring to
give anything back): v_t' = 0 with spin off, and with spin on it rolls, v_t' = (5/7) v_t. The
incident's spin after is omega = (5/2) J_t / (m_a R_a). m* is the reduced mass (m for a wall).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from liggghts_inputs.engine.launch import read_record
from liggghts_inputs.runs.collision import Collision

from .collision import analyse
from .dump import dump_file, read_dump
from .png import save_figure
from .summary import from_record, write_json

#: solid spheres: the contact point's tangential compliance with spin, in units of 1/m*
ROLLING_FACTOR = 3.5


def rigid_body(e_n: float, mu: float, theta_deg: float, spin: bool) -> dict:
    """Rigid-body theory of an oblique impact without initial spin (module docstring): the
    tangential restitution e_t, the rebound angle beta [deg], whether the contact slides
    throughout, and J_t / (m* v_n) (the tangential impulse in units of m* v_n)."""
    th = math.radians(theta_deg)
    tan_th = math.tan(th)  # v_t / v_n
    k = ROLLING_FACTOR if spin else 1.0
    slides = tan_th > k * mu * (1.0 + e_n)
    if slides:
        jt = mu * (1.0 + e_n)  # J_t / (m* v_n)
        e_t = 1.0 - jt / tan_th if tan_th > 0 else 0.0
    else:
        jt = tan_th / k  # the impulse that stops the contact point
        e_t = 1.0 - 1.0 / k
    beta = math.degrees(math.atan2(e_t * tan_th, e_n)) if e_n > 0 else 90.0
    return {"e_t": e_t, "rebound_angle_deg": beta, "gross_sliding": bool(slides), "impulse_ratio": jt}


def measure(traj, col: Collision) -> dict:
    """e_n, e_t, rebound angle, incidence angle and the incident's spin from a collision dump."""
    x, v, w = traj.vector("x"), traj.vector("v"), traj.vector("omega")
    if col.pair.wall:
        n0 = n1 = np.array([0.0, 0.0, -1.0])
        vrel = v[:, 0]
    else:
        sep = x[:, 1] - x[:, 0]
        n = sep / np.linalg.norm(sep, axis=1)[:, None]
        r = traj["radius"]
        touching = (r[:, 0] + r[:, 1] - np.linalg.norm(sep, axis=1)) > 0
        first, last = int(np.argmax(touching)), int(len(touching) - 1 - np.argmax(touching[::-1]))
        # the normal at first touch and at separation (the line of centres turns while the spheres
        # slide past each other; after separation it keeps turning and means nothing for the contact)
        n0, n1 = n[first], n[last]
        vrel = v[:, 0] - v[:, 1]
    v_in, v_out = vrel[0], vrel[-1]
    vn_in = float(v_in @ n0)
    t_in = v_in - vn_in * n0
    vt_in = float(np.linalg.norm(t_in))
    t_hat = t_in / vt_in if vt_in > 0 else np.zeros(3)
    vn_out = float(v_out @ n1)
    t1 = t_hat - float(t_hat @ n1) * n1  # the tangential direction at separation
    t1 = t1 / np.linalg.norm(t1) if np.linalg.norm(t1) > 0 else t1
    vt_out = float((v_out - vn_out * n1) @ t1)
    axis = np.cross(t_hat, n0)  # friction against v_t spins the incident about t x n (n: from it to the other body)
    m_a, r_a = traj["mass"][0, 0], traj["radius"][0, 0]
    return {
        "theta_measured_deg": math.degrees(math.atan2(vt_in, vn_in)),
        "e_n": -vn_out / vn_in,
        "e_t": vt_out / vt_in if vt_in > 0 else None,
        "rebound_angle_deg": math.degrees(math.atan2(vt_out, -vn_out)),
        "spin_after_radps": float(w[-1, 0] @ axis),
        "spin_after_scaled": float(w[-1, 0] @ axis) * r_a / vn_in,  # omega R / v_n
        "incident_mass_kg": float(m_a),
        "incident_radius_m": float(r_a),
    }


def summarise(col: Collision, theta_deg: float, run_dir: Path, dest: Path | None = None) -> dict:
    """Summarise the oblique collision in ``run_dir`` into ``dest``/summary.json (default: beside
    it): the collision's own summary (contact time, normal restitution, energies), the measured
    tangential quantities and the rigid-body theory at the measured e_n."""
    run_dir = Path(run_dir)
    dest = Path(dest) if dest is not None else run_dir.parent
    record = read_record(run_dir)
    traj = read_dump(dump_file(run_dir, "dump.collision"))
    summary, _ = analyse(traj, col)
    m = measure(traj, col)
    theory = rigid_body(m["e_n"], col.pair.mu, theta_deg, col.spin)
    m_star = col.pair.mstar
    vn = col.v
    theory["spin_after_radps"] = (
        (2.5 * theory["impulse_ratio"] * m_star * vn / (m["incident_mass_kg"] * m["incident_radius_m"]))
        if col.spin
        else 0.0
    )
    summary.update(
        {
            "theta_deg": float(theta_deg),
            "speed_mps": math.hypot(col.v, col.vt),
            "mu": col.pair.mu,
            "spin": col.spin,
            "tangential": col.tangential,
            "normal_restitution": m["e_n"],
            "tangential_restitution": m["e_t"],
            "rebound_angle_deg": m["rebound_angle_deg"],
            "spin_after_radps": m["spin_after_radps"],
            "measured": m,
            "theory": theory,
            "theory_definition": "rigid-body Coulomb impact at the measured e_n (postprocess/oblique.py)",
        }
    )
    from_record(summary, record, run_dir)
    write_json(dest / "summary.json", summary)
    return summary


# long: the oblique table and its two-panel figure from the same rows
def outputs(paths, csv: Path, png: Path):
    """The sweep's table and figure: e_t and the rebound angle against theta, DEM and theory."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        parts = Path(p).parts
        rows.append(
            {
                "law": parts[-6],
                "kind": parts[-5],
                "pair": parts[-4],
                "theta_deg": s["theta_deg"],
                "speed_mps": s["speed_mps"],
                "mu": s["mu"],
                "spin": s["spin"],
                "tangential": s["tangential"],
                "normal_restitution": s["normal_restitution"],
                "tangential_restitution": s["tangential_restitution"],
                "rebound_angle_deg": s["rebound_angle_deg"],
                "spin_after_radps": s["spin_after_radps"],
                "contact_time_s": s["contact_time_s"],
                "theory_e_t": s["theory"]["e_t"],
                "theory_beta_deg": s["theory"]["rebound_angle_deg"],
                "theory_spin_radps": s["theory"]["spin_after_radps"],
                "gross_sliding": s["theory"]["gross_sliding"],
            }
        )
    df = pd.DataFrame(rows).sort_values(["law", "kind", "pair", "theta_deg"])
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(csv, index=False, float_format="%.5g")
    groups = list(df.groupby(["kind", "pair"]))
    fig, axes = plt.subplots(2, len(groups), figsize=(4.6 * len(groups), 7.0), layout="constrained", squeeze=False)
    for col, ((kind, pair), g) in enumerate(groups):
        for law, gl in g.groupby("law"):
            th = np.linspace(0.5, 89.0, 300)
            e_n = np.interp(th, gl.theta_deg, gl.normal_restitution)
            spin, mu = bool(gl.spin.iloc[0]), float(gl.mu.iloc[0])
            pairs = (("e_t", "tangential_restitution"), ("rebound_angle_deg", "rebound_angle_deg"))
            for k, (key, dem) in enumerate(pairs):
                ax = axes[k, col]
                ax.plot(
                    th,
                    [rigid_body(e, mu, t, spin)[key] for e, t in zip(e_n, th)],
                    "-",
                    color="k",
                    lw=1,
                    label=f"rigid-body theory, spin {'on' if spin else 'off'}",
                )
                ax.plot(
                    th,
                    [rigid_body(e, mu, t, not spin)[key] for e, t in zip(e_n, th)],
                    ":",
                    color="grey",
                    lw=1,
                    label=f"theory, spin {'off' if spin else 'on'}",
                )
                ax.plot(gl.theta_deg, gl[dem], "o", ms=5, label=f"DEM {law} ({gl.tangential.iloc[0]})")
        axes[0, col].set_title(f"{kind} {pair}, {g.speed_mps.iloc[0]:g} m/s, mu = {g.mu.iloc[0]:g}", fontsize=10)
        axes[0, col].set_ylabel("tangential restitution $e_t = v_t'/v_t$")
        axes[1, col].set_ylabel("rebound angle from the normal [deg]")
        axes[1, col].plot([0, 90], [0, 90], color="0.8", lw=0.8, zorder=0)
        for ax in axes[:, col]:
            ax.set_xlabel("incidence angle from the normal [deg]")
            ax.grid(alpha=0.3)
        axes[0, col].legend(fontsize=7)
    save_figure(fig, png, dpi=130)
    plt.close(fig)
    return df
