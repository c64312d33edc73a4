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

pv.OFF_SCREEN = True

COLOURS = {1: "#e8e4d8", 2: "#b03a2e"}   # atom type 1: bed (nylon), 2: incident (steel)
WINDOW = (1400, 420)


def _spheres(points: np.ndarray, radii: np.ndarray) -> pv.PolyData:
    cloud = pv.PolyData(points)
    cloud["diameter"] = 2.0 * radii
    return cloud.glyph(scale="diameter", orient=False, geom=pv.Sphere(radius=0.5, theta_resolution=20,
                                                                          phi_resolution=20))


def render_frame(traj: Trajectory, frame: int, t_ms: float, path: Path, width: float,
                 height: float, title: str = "") -> Path:
    """One frame of ``traj`` as a PNG; the box [0, width] x [0, height] fills the view."""
    x = traj.vector("x")[frame]
    r = traj["radius"][frame]
    types = traj["type"][frame].astype(int)
    pl = pv.Plotter(off_screen=True, window_size=WINDOW)
    pl.set_background("white")
    for t, colour in COLOURS.items():
        sel = types == t
        if sel.any():
            pl.add_mesh(_spheres(x[sel], r[sel]), color=colour, smooth_shading=True)
    # container: bottom and side walls as thin lines in the plane
    walls = pv.MultipleLines(points=[[0, 0, height], [0, 0, 0], [width, 0, 0], [width, 0, height]])
    pl.add_mesh(walls, color="black", line_width=3)
    pl.camera_position = [(0.5 * width, -1.0, 0.5 * height), (0.5 * width, 0.0, 0.5 * height), (0, 0, 1)]
    pl.enable_parallel_projection()
    pl.camera.parallel_scale = 0.5 * max(height, width * WINDOW[1] / WINDOW[0]) * 1.05
    pl.add_text(f"t = {t_ms:5.1f} ms  {title}", position="upper_left", font_size=12, color="black")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    pl.screenshot(str(path))
    pl.close()
    return path


def render_sequence(traj: Trajectory, times_ms, out_dir: Path, width: float, height: float,
                    title: str = "") -> list[Path]:
    """Every frame of ``traj`` as PNG files frame_000.png, ... in ``out_dir``."""
    return [render_frame(traj, i, t, Path(out_dir) / f"frame_{i:03d}.png", width, height, title)
            for i, t in enumerate(times_ms)]
