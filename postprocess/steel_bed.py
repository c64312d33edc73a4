"""The steel bed (thesis 4.2.3, Fig 4.11) and the bottom studies (thesis 3.2.3, Figs 3.18d, 3.20).

Steel bed: a 20 mm steel particle hits the middle top particle of a 5x1x3
rectangular bed of 20 mm steel. From a sequence that dumps every particle and
every contact force at every step, this module extracts the thesis's event
times, the first maxima of the target-incident and target-particle-2 contact
forces, and the force propagation speed d / (t_max2 - t_max1); the incident's
contact time and rebound velocity come from the rebound run.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from liggghts_inputs.physics import theory
from liggghts_inputs.physics.materials import Pair

from . import thesis, twobody
from .dump import read_dump, read_local_dump, run_dump
from .impact import contact_intervals
from .png import save_figure


def read_contact_forces(path: Path) -> pd.DataFrame:
    """The contact forces in.bed_impact dumps with `contacts 1`: columns step, id1, id2, fx, fy, fz."""
    names = {"c_pairs[1]": "id1", "c_pairs[2]": "id2", "c_pairs[4]": "fx", "c_pairs[5]": "fy", "c_pairs[6]": "fz"}
    df = read_local_dump(path).rename(columns=names)
    return df.astype({"id1": int, "id2": int})


def pair_force(contacts: pd.DataFrame, steps: np.ndarray, a: int, b: int) -> np.ndarray:
    """|F| of the contact between atoms a and b at each step (0 when they do not touch)."""
    sel = contacts[((contacts.id1 == a) & (contacts.id2 == b)) | ((contacts.id1 == b) & (contacts.id2 == a))]
    mag = pd.Series(np.sqrt(sel.fx**2 + sel.fy**2 + sel.fz**2).to_numpy(), index=sel.step.to_numpy())
    mag = mag.groupby(level=0).sum()
    return mag.reindex(steps, fill_value=0.0).to_numpy()


def _cross_up(t, y, after=0.0, need_negative=True):
    """First time after ``after`` where y crosses from < 0 to >= 0 (after having been negative)."""
    seen = not need_negative
    for i in range(1, len(t)):
        if t[i] <= after:
            continue
        if y[i - 1] < 0:
            seen = True
        if seen and y[i - 1] < 0 <= y[i]:
            return float(t[i - 1] + (0 - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))
    return None


def _first_max(t, f, floor=0.02):
    """Time of the first local maximum of f above floor * max(f), refined by a parabola."""
    lim = floor * f.max()
    for i in range(1, len(f) - 1):
        if f[i] > lim and f[i] >= f[i - 1] and f[i] > f[i + 1]:
            den = f[i - 1] - 2 * f[i] + f[i + 1]
            shift = 0.5 * (f[i - 1] - f[i + 1]) / den if den != 0 else 0.0
            return float(t[i] + shift * (t[i + 1] - t[i]))
    return None


#: how each event of Fig 4.11 is measured: per contact episode (a contact episode is a run of steps
#: with a non-zero contact force between the two named particles), as the thesis describes it
EVENT_DEFINITIONS = {
    "incident velocity zero": "the incident's v_z reaches 0 during its first contact with the target "
    "(none if the episode ends with the incident still moving down)",
    "target velocity zero": "the target's v_z reaches 0 during its first contact with particle 2 "
    "(none if that episode ends with the target still moving down)",
    "particle 2 moving up": "particle 2's v_z first turns from < 0 to >= 0",
    "target hits the incident again": "start of the second target-incident contact episode",
    "incident back at its start": "the incident's height first returns to its height at first contact",
}


def _zero_in_episode(t, v, episode):
    """First up-crossing of v through 0 inside the contact episode (start, end), else None."""
    a, b = episode
    a = max(a, 0.0)  # an episode that was going on before the impact (a resting contact)
    tv = _cross_up(t, v, a - 1e-15, need_negative=True)
    return tv if tv is not None and (b is None or tv <= b) else None


# long: Fig 4.11's event times, each defined per contact episode (EVENT_DEFINITIONS), read off one history
#   dump
def analyse_history(settings, summary_path: Path) -> dict:
    """Event times, force maxima and the series behind Fig 4.11 from a `history` sequence."""
    s = json.loads(Path(summary_path).read_text())
    bed = settings.bed(s["bed"])
    frames = read_dump(run_dump(summary_path, "dump.frames"))
    contacts = read_contact_forces(run_dump(summary_path, "dump.contacts"))
    steps = frames.steps
    ids = frames["id"][0].astype(int)
    col = {int(k): n for n, k in enumerate(ids)}
    inc = int(ids.max())
    target, p2, bottom = (bed.column_below_target() + [None, None])[:3]  # top to bottom
    F_ti = pair_force(contacts, steps, inc, target)
    F_t2 = pair_force(contacts, steps, target, p2)
    F_2b = pair_force(contacts, steps, p2, bottom) if bottom else np.zeros(len(steps))
    i0 = int(np.argmax(F_ti > 0))
    t = (steps - steps[i0]) * s["dt_s"]
    vz = {
        k: frames["vz"][:, col[a]]
        for k, a in (("incident", inc), ("target", target), ("particle 2", p2), ("bottom middle", bottom))
        if a
    }
    tracked = (("incident", inc), ("target", target), ("particle 2", p2), ("bottom middle", bottom))
    z = {k: frames["z"][:, col[a]] - frames["z"][i0, col[a]] for k, a in tracked if a}
    touch_ti = contact_intervals(t, F_ti > 0)
    touch_t2 = [iv for iv in contact_intervals(t, F_t2 > 0) if iv[1] is None or iv[1] > 0.0]
    events = {
        "incident velocity zero": _zero_in_episode(t, vz["incident"], touch_ti[0]),
        "target velocity zero": _zero_in_episode(t, vz["target"], touch_t2[0]) if touch_t2 else None,
        "particle 2 moving up": _cross_up(t, vz["particle 2"], 0.0),
        "target hits the incident again": touch_ti[1][0] if len(touch_ti) > 1 else None,
        "incident back at its start": _cross_up(t, z["incident"], 1e-6, need_negative=True),
    }
    t1, t2 = _first_max(t, F_ti), _first_max(t, F_t2)
    d = bed.d
    c_prop = d / (t2 - t1) if (t1 is not None and t2 is not None and t2 > t1) else None
    m = bed.material
    c_bar = math.sqrt(m.E / m.rho)
    c_long = math.sqrt(m.E * (1 - m.nu) / (m.rho * (1 + m.nu) * (1 - 2 * m.nu)))
    series = pd.DataFrame(
        {
            "t_s": t,
            **{f"vz_{k}": v for k, v in vz.items()},
            **{f"dz_{k}": v for k, v in z.items()},
            "F_target_incident_N": F_ti,
            "F_target_particle2_N": F_t2,
            "F_particle2_bottom_N": F_2b,
        }
    )
    after_first = touch_ti[0][1] if touch_ti and touch_ti[0][1] is not None else None
    v_after = float(np.interp(after_first, t, vz["incident"])) if after_first is not None else None
    episode_ends = {
        "first target-incident contact ends": after_first,
        "first target-particle 2 contact ends": touch_t2[0][1] if touch_t2 else None,
    }
    return {
        "law": s["law"],
        "events_s": events,
        "episode_ends_s": episode_ends,
        "incident_velocity_after_first_contact_mps": v_after,
        "force_max_target_incident_s": t1,
        "force_max_target_particle2_s": t2,
        "propagation_speed_mps": c_prop,
        "sound_speed_bar_mps": c_bar,
        "sound_speed_longitudinal_mps": c_long,
        "contacts_target_incident": touch_ti,
        "series": series,
    }


def _law_rows(law: str, imp: dict, h: dict, tau: float) -> list[dict]:
    """The table's rows of one law's run: its events, its contact episodes' ends, the observables the
    thesis quotes (with its DEM and experiment values), and the scales beside them."""

    def row(observable, project, thesis_dem=None, experiment=None, **note):
        return {
            "law": law,
            "observable": observable,
            "project": project,
            "thesis_dem": thesis_dem,
            "experiment": experiment,
            **note,
        }

    def ms(tv):
        return 1e3 * tv if tv is not None else None

    rows = [
        row(
            f"event: {ev} [ms]",
            ms(tv),
            thesis.STEEL_BED_EVENTS_MS[ev],
            note=EVENT_DEFINITIONS[ev] if tv is not None else "never: " + EVENT_DEFINITIONS[ev],
        )
        for ev, tv in h["events_s"].items()
    ]
    rows += [row(f"{name} [ms]", ms(tv)) for name, tv in h["episode_ends_s"].items()]
    t_c = (imp["last_separation_s"] - imp["first_contact_s"]) if imp["last_separation_s"] else None
    quoted = {
        "incident contact time [ms]": 1e3 * t_c if t_c else None,
        "rebound velocity [m/s]": imp["rebound_velocity_mps"],
        "first force maximum, target-incident [ms]": 1e3 * h["force_max_target_incident_s"],
        "first force maximum, target-particle 2 [ms]": 1e3 * h["force_max_target_particle2_s"],
        "force propagation speed [m/s]": h["propagation_speed_mps"],
    }
    for key, val in quoted.items():
        note = "first contact to final separation" if key.startswith("incident contact") else None
        rows.append(row(key, val, *thesis.STEEL_BED[key], note=note))
    rows += [
        row("incident velocity after its first contact [m/s]", h["incident_velocity_after_first_contact_mps"]),
        row("steel-steel Hertz contact time at the impact speed, eq 4.4 [ms]", 1e3 * tau),
        row("speed of sound in steel, bar sqrt(E/rho) [m/s]", h["sound_speed_bar_mps"]),
        row("speed of sound in steel, longitudinal [m/s]", h["sound_speed_longitudinal_mps"]),
    ]
    return rows


def _plot(drawn: list, sb: dict, png: Path) -> None:
    """Fig 4.11's panels: one column of three (velocity, displacement, contact force) per law drawn."""
    colours = {"incident": "tab:red", "target": "tab:blue", "particle 2": "tab:green", "bottom middle": "tab:purple"}
    n = max(len(drawn), 1)
    fig, axes = plt.subplots(
        3, n, figsize=(4.2 * n + 1.0, 9.5), sharex=True, sharey="row", layout="constrained", squeeze=False
    )
    for col, (law, h, ts) in enumerate(drawn):
        ax_v, ax_z, ax_f = axes[:, col]
        tm = 1e3 * ts.t_s
        for name, c in colours.items():
            if f"vz_{name}" in ts:
                ax_v.plot(tm, ts[f"vz_{name}"], color=c, lw=1.1, label=name)
                ax_z.plot(tm, 1e6 * ts[f"dz_{name}"], color=c, lw=1.1, label=name)
        ax_f.plot(tm, ts.F_target_incident_N, color="tab:red", lw=1.1, label="target–incident")
        ax_f.plot(tm, ts.F_target_particle2_N, color="tab:green", lw=1.1, label="target–particle 2")
        ax_f.plot(tm, ts.F_particle2_bottom_N, color="tab:purple", lw=1.1, label="particle 2–bottom middle")
        for tv in thesis.STEEL_BED_EVENTS_MS.values():
            for ax in (ax_v, ax_z, ax_f):
                ax.axvline(tv, color="grey", ls=":", lw=0.8)
        for tv in h["events_s"].values():
            if tv is not None:
                ax_v.plot(1e3 * tv, 0, "o", mfc="none", color="k", ms=6)
        ax_v.set_title({"gaebler": "thesis law"}.get(law, f"stock {law}"), fontsize=10)
        ax_f.set_xlabel("time after first contact [ms]")
    if drawn:
        axes[0, 0].set_ylabel("(b) vertical velocity [m/s]")
        axes[1, 0].set_ylabel("(c) vertical displacement [µm]")
        axes[2, 0].set_ylabel("(d) contact force [N]")
        axes[0, 0].legend(fontsize=7, loc="lower right")
        axes[2, 0].legend(fontsize=7, loc="upper right")
        for ev, tv in thesis.STEEL_BED_EVENTS_MS.items():
            axes[0, 0].text(
                tv,
                0.98,
                ev,
                rotation=90,
                fontsize=6,
                va="top",
                ha="right",
                color="grey",
                transform=axes[0, 0].get_xaxis_transform(),
            )
    fig.suptitle(
        f"Thesis Fig 4.11: 20 mm steel on a 5x1x3 steel bed, {sb['v']:g} m/s\n"
        "dotted: the thesis's event times; circles: the project's (per contact episode)",
        fontsize=10,
    )
    save_figure(fig, png, dpi=130)
    plt.close(fig)


def steel_bed_outputs(settings, inputs: dict, png: Path, csv: Path, table: Path):
    """Fig 4.11 (b velocity, c displacement, d contact force) and the table of numbers.

    One column of three panels per law (the thesis's b, c, d), so that every panel carries the
    four particles of one run; dotted lines are the thesis's event times, markers the project's
    (events defined per contact episode: EVENT_DEFINITIONS)."""
    laws = sorted({k.rsplit("_", 1)[0] for k in inputs}, key=lambda law: (law != "gaebler", law))
    rows, series, drawn = [], [], []
    sb = settings.cfg["steel_bed"]
    pair = Pair(settings.material(sb["incident"]), settings.bed(sb["bed"]).material)
    tau = theory.hertz_contact_time(pair, sb["v"])
    for law in laws:
        imp = json.loads(Path(inputs[f"{law}_impact"]).read_text())
        hist = json.loads(Path(inputs[f"{law}_history"]).read_text())
        failed = imp.get("engine_failure") or hist.get("engine_failure")
        if failed:  # e.g. LIGGGHTS's thornton_ning producing NaN: reported, not drawn
            rows.append(
                {
                    "law": law,
                    "observable": "engine failure",
                    "project": None,
                    "thesis_dem": None,
                    "experiment": None,
                    "note": failed.splitlines()[-1][:200],
                }
            )
            continue
        h = analyse_history(settings, inputs[f"{law}_history"])
        ts = h["series"]
        ts = ts[(ts.t_s <= 0.6e-3) & (ts.t_s >= -0.02e-3)]
        drawn.append((law, h, ts))
        rows += _law_rows(law, imp, h, tau)
        series.append(ts.assign(law=law))
    _plot(drawn, sb, png)
    (pd.concat(series) if series else pd.DataFrame()).to_csv(csv, index=False, float_format="%.6g")
    out = pd.DataFrame(rows)
    table.parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(table, index=False, float_format="%.5g")
    return out


def bare_bottom_figure(settings, paths, png: Path, csv: Path):
    """Fig 3.18d: the 5 mm steel particle on the bare perspex bottom (0 layers): its velocity ratio
    (the normal restitution of a sphere-wall collision) against the experiment's ~80 %."""
    rows = []
    for p in paths:
        s = json.loads(Path(p).read_text())
        rows.append(
            {"law": s["parameters"]["law"], "v_mps": s["parameters"]["v_mps"], "velocity_ratio": s["restitution"]}
        )
    df = pd.DataFrame(rows).sort_values(["law", "v_mps"])
    b = settings.cfg["bottom"]["bare"]
    pair = settings.pair(f"{b['incident']}-{b['wall']}", wall=True)
    fig, ax = plt.subplots(figsize=(6.5, 4.3))
    ax.axhline(thesis.EXPERIMENT_BAND[0][0], color="grey", lw=6, alpha=0.4, label="experiment ≈ 80 % (Fig 3.18d)")
    for law, g in df.groupby("law"):
        ax.plot(g.v_mps, g.velocity_ratio, "o-" if law == "gaebler" else "s--", label=f"DEM {law}")
    vv = np.linspace(df.v_mps.min(), df.v_mps.max(), 50)
    tb = [twobody.collide(pair, v).e for v in vv]
    ax.plot(vv, tb, "k:", label="two-body model (eq 2.5)")
    ax.set_xlabel("incident velocity [m/s]")
    ax.set_ylabel("velocity ratio")
    ax.set_ylim(0, 1.05)
    ax.set_title("5 mm steel on the bare perspex bottom (0 layers)")
    ax.legend(fontsize=8)
    save_figure(fig, png, dpi=130, bbox_inches="tight")
    plt.close(fig)
    two_body = pd.DataFrame({"law": "", "v_mps": vv, "velocity_ratio": tb, "model": "two-body"})
    pd.concat([df.assign(model="DEM"), two_body]).to_csv(csv, index=False, float_format="%.6g")


def bottom_energy(settings, sequence_summary: Path) -> dict:
    """Peak elastic energy the bed-bottom contacts take up during the impact (above the settled
    value), Hertz (2/5) k delta^(5/2) of every bottom contact, from the frames of a `bottom` sequence."""
    s = json.loads(Path(sequence_summary).read_text())
    bed = settings.bed(s["bed"])
    fr = read_dump(run_dump(sequence_summary, "dump.frames"))
    pair = Pair(bed.material, bed.bottom_material, wall=True)
    mask = fr["type"][0] == 1
    d = np.clip(fr["radius"][:, mask] - fr["z"][:, mask], 0, None)
    k = 4.0 / 3.0 * pair.Estar * np.sqrt(fr["radius"][:, mask])
    e = np.sum(0.4 * k * d**2.5, axis=1)
    return {"peak_extra_J": float(np.max(e - e[0])), "settled_J": float(e[0])}


def compliant_bottom_figure(settings, inputs: dict, png: Path, csv: Path):
    """Fig 3.20 counterpart: velocity ratio of a 4.5 m/s case-1 impact on the 9-layer bed against
    the bottom's Young's modulus, and the energy the bottom takes up."""
    c = settings.cfg["bottom"]["compliant"]
    rows = []
    for name in c["bottoms"]:
        imp = json.loads(Path(inputs[f"impact_{name}"]).read_text())
        en = bottom_energy(settings, Path(inputs[f"sequence_{name}"]))
        ke = imp["incident_kinetic_energy_J"]
        rows.append(
            {
                "bottom": name,
                "E_bottom_Pa": settings.material(name).E,
                "velocity_ratio": imp["velocity_ratio"],
                "bed_kinetic_end_over_incident": imp["bed_kinetic_energy_ratio"],
                "bottom_peak_elastic_over_incident": en["peak_extra_J"] / ke,
                "settled_bed_ratio_to_incident": imp["settled_bed_ratio_to_incident"],
            }
        )
    df = pd.DataFrame(rows).sort_values("E_bottom_Pa")
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.2), layout="constrained")
    ax.semilogx(df.E_bottom_Pa, df.velocity_ratio, "o-", label="DEM (thesis law)")
    lo, hi = thesis.EXPERIMENT_BAND[c["layers"]]
    ax.axhspan(lo, hi, xmin=0.9, xmax=1.0, color="grey", alpha=0.3, label=f"experiment on perspex ({lo:.0%}–{hi:.0%})")
    ax.annotate(
        "experiment on foam rubber:\nclearly lower (Fig 3.20)",
        (df.E_bottom_Pa.min(), lo),
        fontsize=8,
        xytext=(0, -40),
        textcoords="offset points",
    )
    ax.set_xlabel("Young's modulus of the bottom [Pa]")
    ax.set_ylabel("velocity ratio")
    ax.set_ylim(0, 0.6)
    ax.set_title(f"{c['layers']} layers, case {c['case']}, {c['v']:g} m/s", fontsize=9)
    ax.legend(fontsize=8)
    ax2.semilogx(
        df.E_bottom_Pa, df.bottom_peak_elastic_over_incident, "o-", label="peak elastic energy in the bottom contacts"
    )
    ax2.semilogx(
        df.E_bottom_Pa, df.bed_kinetic_end_over_incident, "s--", label="bed kinetic energy at the end of the run"
    )
    ax2.set_xlabel("Young's modulus of the bottom [Pa]")
    ax2.set_ylabel("fraction of the incident kinetic energy")
    ax2.legend(fontsize=8)
    fig.suptitle("A compliant bottom under the nylon bed (thesis Fig 3.20/3.21)")
    save_figure(fig, png, dpi=130)
    plt.close(fig)
    df.to_csv(csv, index=False, float_format="%.6g")
