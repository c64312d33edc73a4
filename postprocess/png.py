"""Every PNG the package writes, as a 256-colour palette image.

Matplotlib and VTK write full-colour PNGs (RGBA, 8 bits a channel), although a plot of lines and
markers, or a scene of spheres in two colours, has far fewer distinct colours than that. Written as a
palette of 256 colours (median cut, no dithering) and zlib's best compression, the figures of `make
figures` take a third of the bytes (7.7 MB -> 2.6 MB) and so does the HTML report that embeds them,
with no difference visible at the figures' resolution (docs/outputs.md).
"""

from __future__ import annotations

import os
from pathlib import Path

from PIL import Image

COLOURS = 256


def compact(path: str | Path) -> Path:
    """Rewrite the PNG at ``path`` as a palette image (atomically: a partly written file is never
    left under the name)."""
    path = Path(path)
    with Image.open(path) as im:
        rgb = im.convert("RGB")
    tmp = path.with_name(path.name + ".part")
    rgb.quantize(COLOURS, dither=Image.Dither.NONE).save(tmp, format="PNG", optimize=True)
    os.replace(tmp, path)
    return path


def save_figure(fig, path: str | Path, **savefig_kwargs) -> Path:
    """``fig.savefig(path, **savefig_kwargs)`` (a Matplotlib figure), then :func:`compact`."""
    path = Path(path)
    fig.savefig(path, **savefig_kwargs)
    return compact(path)
