"""Figures as palette PNGs (postprocess/png.py): smaller, and the same picture to the eye."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from postprocess.png import COLOURS, save_figure  # noqa: E402


def _figure():
    fig, ax = plt.subplots(figsize=(5, 4))
    x = np.linspace(0.0, 10.0, 200)
    for k in range(6):
        ax.plot(x, np.sin(x + k), label=f"k = {k}")
    ax.scatter(x[::10], np.cos(x[::10]), c=x[::10], cmap="viridis")
    ax.legend()
    return fig


def test_a_figure_is_a_palette_png_of_the_same_picture(tmp_path):
    """A plot of six lines, a colour-mapped scatter and a legend, written full-colour by Matplotlib and
    through save_figure: the second is a palette image of at most 256 colours, of the same size, at
    most half the bytes, and differs from the first by less than one level of 255 on average, by more
    than 32 levels in fewer than 0.5 % of the pixel values (anti-aliased edges), with no part-written
    file left beside it."""
    fig = _figure()
    full, small = tmp_path / "full.png", tmp_path / "small.png"
    fig.savefig(full, dpi=100)
    save_figure(fig, small, dpi=100)
    plt.close(fig)
    with Image.open(small) as im:
        assert im.mode == "P"
        assert len(im.getcolors(maxcolors=COLOURS + 1)) <= COLOURS
        b = np.asarray(im.convert("RGB")).astype(int)
    with Image.open(full) as im:
        a = np.asarray(im.convert("RGB")).astype(int)
    assert a.shape == b.shape
    diff = np.abs(a - b)
    assert diff.mean() < 1.0
    assert (diff > 32).mean() < 0.005
    assert small.stat().st_size <= 0.5 * full.stat().st_size
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full.png", "small.png"]
