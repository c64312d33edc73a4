"""Picture sequences as ParaView time series: one ``.vtu`` per frame and a ``.pvd`` that lists them.

Every frame of a sequence's ``dump.frames`` becomes an unstructured grid of vertices (one per
particle) with the point data DEM users colour and glyph by: ``radius`` [m], ``velocity`` [m/s]
(vector), ``speed`` [m/s], ``type`` (1 bed, 2 incident), ``id``, and ``omega`` [rad/s] where the dump
has it, in single precision (7 significant digits: a picture needs no more, and a series takes half
the space). ``series.pvd`` gives each frame its simulated time [s] after the impact's start, so ParaView's
time controls step through the impact (open series.pvd; Glyph filter, Sphere, scale by radius,
scale factor 2, shows the particles to size).
"""

from __future__ import annotations

import json
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from .dump import Trajectory, read_dump, run_dump


def frame_grid(traj: Trajectory, k: int):
    """Frame ``k`` of a dump as a PyVista unstructured grid of vertices with the point data above."""
    import pyvista as pv

    f32 = np.float32
    pts = np.column_stack([traj["x"][k], traj["y"][k], traj["z"][k]]).astype(f32)
    grid = pv.PolyData(pts).cast_to_unstructured_grid()
    vel = np.column_stack([traj["vx"][k], traj["vy"][k], traj["vz"][k]])
    grid.point_data["radius"] = traj["radius"][k].astype(f32)
    grid.point_data["velocity"] = vel.astype(f32)
    grid.point_data["speed"] = np.linalg.norm(vel, axis=1).astype(f32)
    grid.point_data["type"] = traj["type"][k].astype(np.int32)
    grid.point_data["id"] = traj["id"][k].astype(np.int32)
    if "omegax" in traj.columns:
        omega = np.column_stack([traj["omegax"][k], traj["omegay"][k], traj["omegaz"][k]])
        grid.point_data["omega"] = omega.astype(f32)
    return grid


def write_pvd(entries, path: Path):
    """A ParaView collection file: ``entries`` are (time [s], file name relative to ``path``)."""
    lines = [
        '<?xml version="1.0"?>',
        '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
        "  <Collection>",
    ]
    lines += [f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(name)}/>' for t, name in entries]
    lines += ["  </Collection>", "</VTKFile>"]
    Path(path).write_text("\n".join(lines) + "\n")


def sequence_series(summary_path: Path, out_dir: Path) -> Path:
    """Write the sequence of ``summary_path`` (its run's dump.frames) as ``out_dir``/series.pvd."""
    summary_path = Path(summary_path)
    s = json.loads(summary_path.read_text())
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pvd = out_dir / "series.pvd"
    try:
        frames = run_dump(summary_path, "dump.frames")
    except FileNotFoundError:
        frames = None
    if s.get("engine_failure") or frames is None:
        # a run the engine did not finish, or a bed that was not valid (LIGGGHTS's thornton_ning):
        # an empty series, and the reason beside it
        write_pvd([], pvd)
        (out_dir / "NOT_RUN.txt").write_text((s.get("engine_failure") or "no dump.frames") + "\n")
        return pvd
    traj = read_dump(frames)
    times = (traj.steps - traj.steps[0]) * s["dt_s"]
    entries = []
    for k in range(len(traj.steps)):
        name = f"frame_{k:04d}.vtu"
        frame_grid(traj, k).save(out_dir / name)
        entries.append((float(times[k]), name))
    write_pvd(entries, pvd)
    return pvd
