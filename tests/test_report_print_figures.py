"""The PDF's figures are sized for the printed page: flattened to RGB, at most the print resolution over their box."""

from pathlib import Path

import numpy as np
from PIL import Image

from qsusp.report import print_figures


def _figure(path, size, mode="RGBA"):
    rng = np.random.default_rng(0)
    pixels = rng.integers(0, 256, size=(size[1], size[0], len(mode)), dtype=np.uint8)
    Image.fromarray(pixels, mode).save(path)


def test_figures_flattened_and_resampled_to_the_page(tmp_path):
    figures = tmp_path / "figures"
    figures.mkdir()
    (tmp_path / "report").mkdir()  # the HTML's directory, its figures at ../figures
    _figure(figures / "wide.png", (3000, 1000))  # 3000 px over a 100 mm box at 254 dpi (1000 px): resampled
    _figure(figures / "small.png", (400, 300))  # within the box: keeps its pixels
    work = tmp_path / "work"
    work.mkdir()
    html = ('<p><img src="../figures/wide.png" alt="a"></p><img alt="b" src="../figures/small.png">'
            '<img src="../figures/wide.png">')
    out = print_figures(html, tmp_path / "report", work, 254.0, (100.0, 200.0))
    sources = [part.split('"')[0] for part in out.split('src="')[1:]]
    assert len(sources) == 3 and sources[0] == sources[2] != sources[1]  # one print version per figure
    assert all(s.startswith("file://") for s in sources)
    with Image.open(work / "figure_0.png") as wide, Image.open(work / "figure_1.png") as small:
        assert wide.mode == small.mode == "RGB"
        assert wide.size == (1000, 333)
        assert small.size == (400, 300)
    assert 'alt="a"' in out and 'alt="b"' in out


def test_transparent_pixels_print_white(tmp_path):
    Image.new("RGBA", (10, 10), (255, 0, 0, 0)).save(tmp_path / "clear.png")
    work = tmp_path / "work"
    work.mkdir()
    print_figures('<img src="clear.png">', tmp_path, work, 150.0, (100.0, 100.0))
    with Image.open(Path(work) / "figure_0.png") as image:
        assert image.getpixel((5, 5)) == (255, 255, 255)
