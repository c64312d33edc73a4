"""Figures as palette PNGs where that shows the same picture (postprocess/png.py)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from PIL import Image

from postprocess.png import COLOURS, palette_fits, save_figure


def _pixels(path):
    with Image.open(path) as im:
        return im.mode, np.asarray(im.convert("RGB")).astype(int)


def _both(fig, tmp_path):
    full, small = tmp_path / "full.png", tmp_path / "small.png"
    fig.savefig(full, dpi=100)
    save_figure(fig, small, dpi=100)
    plt.close(fig)
    return full, small


def test_a_plot_is_a_palette_png_of_the_same_picture(tmp_path):
    """A plot of six lines, a colour-mapped scatter and a legend, written full-colour by Matplotlib and
    through save_figure: the second is a palette image of at most 256 colours, of the same size, at
    most half the bytes, differs from the first by less than one level of 255 on average and fits it
    block by block (palette_fits), with no part-written file left beside it."""
    fig, ax = plt.subplots(figsize=(5, 4))
    x = np.linspace(0.0, 10.0, 200)
    for k in range(6):
        ax.plot(x, np.sin(x + k), label=f"k = {k}")
    ax.scatter(x[::10], np.cos(x[::10]), c=x[::10], cmap="viridis")
    ax.legend()
    full, small = _both(fig, tmp_path)
    (_, a), (mode, b) = _pixels(full), _pixels(small)
    assert mode == "P"
    with Image.open(small) as im:
        assert len(im.getcolors(maxcolors=COLOURS + 1)) <= COLOURS
    assert a.shape == b.shape
    assert np.abs(a - b).max(axis=2).mean() < 1.0
    assert palette_fits(Image.fromarray(a.astype(np.uint8)), Image.open(small))
    assert small.stat().st_size <= 0.5 * full.stat().st_size
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full.png", "small.png"]


def test_a_shaded_scene_with_a_colour_bar_stays_full_colour_pixel_for_pixel(tmp_path):
    """Shaded surfaces in many shades (a scene of spheres, as the 3D bed coloured by speed is) beside a
    colour bar of the whole viridis map: 256 colours, most of them spent on the shades, would merge
    bands of the bar, so save_figure keeps the picture full-colour, every pixel as Matplotlib drew it.
    With the check left out (any picture as a palette) the bar's bands merge and this fails."""
    y, x = np.mgrid[0:1:400j, 0:1:500j]
    fig, (ax, cax) = plt.subplots(1, 2, figsize=(6, 4), gridspec_kw={"width_ratios": [12, 1]})
    shade = 0.3 + 0.7 * np.abs(np.sin(9 * x) * np.sin(7 * y))
    ax.imshow(plt.get_cmap("copper")(y)[..., :3] * shade[..., None], interpolation="bilinear")
    cax.imshow(np.linspace(1.0, 0.0, 256)[:, None], cmap="viridis", aspect="auto")
    full, small = _both(fig, tmp_path)
    (_, a), (mode, b) = _pixels(full), _pixels(small)
    assert mode == "RGB"
    assert np.array_equal(a, b)
    rgb = Image.fromarray(a.astype(np.uint8))
    assert not palette_fits(rgb, rgb.quantize(COLOURS, dither=Image.Dither.NONE))
