"""PyVista scenes of a bed, rendered off screen (thesis Figs 4.7, G.1).

Spheres are drawn in their true sizes, bed and incident particles in two
colours, through a fixed front camera (looking along +y at the x-z plane, with
parallel projection) so that frames of one sequence, and of different runs,
are comparable. Each frame carries its time after impact.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyvista as pv

from .dump import Trajectory
from .png import compact

pv.OFF_SCREEN = True

COLOURS = {1: "#e8e4d8", 2: "#b03a2e"}  # atom type 1: bed (nylon), 2: incident (steel)
WINDOW = (1400, 420)


def screenshot(pl: pv.Plotter, path: Path) -> Path:
    """Write the plotter's picture to ``path`` (its directory made; a palette PNG where that shows
    the same picture, :mod:`postprocess.png`) and close it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    pl.screenshot(str(path))
    pl.close()
    return compact(path)


def spheres(points: np.ndarray, radii: np.ndarray) -> pv.PolyData:
    cloud = pv.PolyData(points)
    cloud["diameter"] = 2.0 * radii
    return cloud.glyph(
        scale="diameter", orient=False, geom=pv.Sphere(radius=0.5, theta_resolution=20, phi_resolution=20)
    )


def render_frame(
    traj: Trajectory, frame: int, t_ms: float, path: Path, width: float, height: float, title: str = ""
) -> Path:
    """One frame of ``traj`` as a PNG; the box [0, width] x [0, height] fills the view."""
    x = traj.vector("x")[frame]
    r = traj["radius"][frame]
    types = traj["type"][frame].astype(int)
    pl = pv.Plotter(off_screen=True, window_size=WINDOW)
    pl.set_background("white")
    for t, colour in COLOURS.items():
        sel = types == t
        if sel.any():
            pl.add_mesh(spheres(x[sel], r[sel]), color=colour, smooth_shading=True)
    # container: bottom and side walls as thin lines in the plane
    walls = pv.MultipleLines(points=[[0, 0, height], [0, 0, 0], [width, 0, 0], [width, 0, height]])
    pl.add_mesh(walls, color="black", line_width=3)
    pl.camera_position = [(0.5 * width, -1.0, 0.5 * height), (0.5 * width, 0.0, 0.5 * height), (0, 0, 1)]
    pl.enable_parallel_projection()
    pl.camera.parallel_scale = 0.5 * max(height, width * WINDOW[1] / WINDOW[0]) * 1.05
    pl.add_text(f"t = {t_ms:5.1f} ms  {title}", position="upper_left", font_size=12, color="black")
    return screenshot(pl, path)


def render_sequence(
    traj: Trajectory, times_ms, out_dir: Path, width: float, height: float, title: str = ""
) -> list[Path]:
    """Every frame of ``traj`` as PNG files frame_000.png, ... in ``out_dir``."""
    return [
        render_frame(traj, i, t, Path(out_dir) / f"frame_{i:03d}.png", width, height, title)
        for i, t in enumerate(times_ms)
    ]


# long: one PyVista scene: the cut, the spheres, the colours, the camera and the frame, in the order VTK needs
#   them
def render_cutaway(
    traj: Trajectory,
    frames: list[int],
    times_ms,
    path: Path,
    box,
    cut_y: float,
    title: str = "",
    window=(1400, 1000),
    labels: list[str] | None = None,
) -> Path:
    """A three-dimensional bed and its impact, cut open: one panel per frame of ``frames``, every
    particle behind the vertical plane y = ``cut_y`` through the impact point (the front half
    removed), the bed coloured by its speed |v| (one logarithmic scale for all panels, so the
    spreading wave can be compared), the incident in red, seen obliquely from the front.
    ``box``: (xlo, xhi, ylo, yhi) of the container; ``labels``: each panel's text (default: its time)."""
    xlo, xhi, ylo, yhi = box
    x_all, v_all = traj.vector("x"), traj.vector("v")
    types_all = traj["type"].astype(int)
    speeds = [np.linalg.norm(v_all[f][types_all[f] == 1], axis=1) for f in frames]
    top = max(float(np.percentile(s, 99.5)) for s in speeds)
    clim = (max(top * 1e-4, 1e-12), max(top, 1e-11))
    cols = 2 if len(frames) > 1 else 1
    rows = -(-len(frames) // cols)
    pl = pv.Plotter(off_screen=True, window_size=window, shape=(rows, cols), border=False)
    zmax = float(np.max(x_all[frames[0]][:, 2])) * 1.4
    for k, f in enumerate(frames):
        pl.subplot(k // cols, k % cols)
        pl.set_background("white")
        x, r, types = x_all[f], traj["radius"][f], types_all[f]
        keep = x[:, 1] >= cut_y - 0.25 * r  # the back half, and the row the cut runs through
        bed = keep & (types == 1)
        if bed.any():
            cloud = spheres(x[bed], r[bed])
            speed = np.repeat(
                np.clip(np.linalg.norm(v_all[f][bed], axis=1), clim[0], None), cloud.n_points // int(bed.sum())
            )
            cloud["speed [m/s]"] = speed
            pl.add_mesh(
                cloud,
                scalars="speed [m/s]",
                cmap="viridis",
                log_scale=True,
                clim=clim,
                smooth_shading=True,
                show_scalar_bar=(k == len(frames) - 1),
                scalar_bar_args={"color": "black", "title_font_size": 14, "label_font_size": 12},
            )
        inc = types == 2
        if inc.any():
            pl.add_mesh(spheres(x[inc], r[inc]), color=COLOURS[2], smooth_shading=True)
        floor = pv.Plane(
            center=(0.5 * (xlo + xhi), 0.5 * (cut_y + yhi), 0.0),
            direction=(0, 0, 1),
            i_size=xhi - xlo,
            j_size=yhi - cut_y,
        )
        pl.add_mesh(floor, color="#cccccc", opacity=0.6)
        cx, cy = 0.5 * (xlo + xhi), cut_y
        span = max(xhi - xlo, zmax)
        pl.camera_position = [
            (cx + 0.6 * span, cy - 1.7 * span, 1.5 * span),
            (cx, 0.5 * (cut_y + yhi), 0.25 * zmax),
            (0, 0, 1),
        ]
        text = labels[k] if labels else f"t = {times_ms[k]:.2f} ms after the start"
        pl.add_text(text, position="upper_left", font_size=11, color="black")
    if title:
        pl.subplot(rows - 1, 0)
        pl.add_text(title, position="lower_left", font_size=8, color="black")
    return screenshot(pl, path)
