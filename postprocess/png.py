"""Every PNG the package writes, as a 256-colour palette image where that shows the same picture.

Matplotlib and VTK write full-colour PNGs (RGBA, 8 bits a channel), although a plot of lines and
markers, or a scene of spheres in two colours, has far fewer distinct colours than that. Written as a
palette of 256 colours (median cut, no dithering) and zlib's best compression, the figures of `make
figures` take about a third of the bytes and so does the HTML report that embeds them. A picture with
smooth colour maps over shaded surfaces (the 3D bed coloured by speed) has tens of thousands of
colours, and 256 of them would merge whole bands of its colour bar. So the picture is compared in
blocks of ``BLOCK`` x ``BLOCK`` pixels (an anti-aliased edge, off by a few levels in a pixel or two,
averages out in its block; a merged band does not): a palette image is kept only if no more than
``MAX_OFF_FRACTION`` of its blocks differ in their mean colour from the full-colour picture's by more
than ``MAX_OFF_LEVELS`` of 255 in any channel; otherwise the picture is written full-colour (without
its alpha channel when that is opaque), pixel for pixel the same (docs/outputs.md).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from PIL import Image

COLOURS = 256
#: the side of the blocks compared [pixels]
BLOCK = 4
#: a block whose mean colour is this many levels of 255 off the full-colour one, in any channel, is off
MAX_OFF_LEVELS = 16
#: the largest fraction of off blocks a palette image may have (the figures of `make figures`: up to
#: 0.03 %; the 3D bed coloured by speed, whose colour bar would lose its blue band: 0.59 %)
MAX_OFF_FRACTION = 2.5e-3


def palette_fits(rgb: Image.Image, pal: Image.Image) -> bool:
    """Whether the palette image ``pal`` shows the full-colour ``rgb`` (module doc)."""
    a = np.asarray(rgb, dtype=float)
    b = np.asarray(pal.convert("RGB"), dtype=float)
    h, w = (a.shape[0] // BLOCK) * BLOCK, (a.shape[1] // BLOCK) * BLOCK
    if h == 0 or w == 0:
        return bool(np.array_equal(a, b))

    def blocks(x):
        return x[:h, :w].reshape(h // BLOCK, BLOCK, w // BLOCK, BLOCK, 3).mean(axis=(1, 3))

    off = np.abs(blocks(a) - blocks(b)).max(axis=2) > MAX_OFF_LEVELS
    return float(off.mean()) <= MAX_OFF_FRACTION


def compact(path: str | Path) -> Path:
    """Rewrite the PNG at ``path`` as small as it can be written for the same picture (module doc),
    atomically: a partly written file is never left under the name."""
    path = Path(path)
    with Image.open(path) as im:
        im.load()
    opaque = im.mode == "RGB" or (im.mode == "RGBA" and im.getextrema()[3][0] == 255)
    if not opaque:
        return path  # a picture with transparency is kept as it was written
    rgb = im.convert("RGB")
    pal = rgb.quantize(COLOURS, dither=Image.Dither.NONE)
    out = pal if palette_fits(rgb, pal) else rgb
    tmp = path.with_name(path.name + ".part")
    out.save(tmp, format="PNG", optimize=True)
    os.replace(tmp, path)
    return path


def save_figure(fig, path: str | Path, **savefig_kwargs) -> Path:
    """``fig.savefig(path, **savefig_kwargs)`` (a Matplotlib figure), then :func:`compact`."""
    path = Path(path)
    fig.savefig(path, **savefig_kwargs)
    return compact(path)
