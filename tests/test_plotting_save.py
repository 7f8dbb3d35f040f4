"""save_figure draws a laid-out figure once, and its PNG is the one matplotlib's own savefig writes."""

import io

import matplotlib.pyplot as plt
import numpy as np

from qsusp.plotting import response_figure, save_figure, tradeoff_figure


def _figures():
    f = np.linspace(0.25, 15.0, 60)
    response = np.stack([np.stack([1.0 / (1 + 1j * f * k), 1e4 / (1 + f * k), 0.1 / (1 + f**2 * k)], axis=-1)
                         for k in (0.5, 1.0)])
    yield lambda: response_figure(f, response, np.abs(response) ** 2, ["a", "b"], title="test")
    yield lambda: tradeoff_figure({"1.5 cm": (np.array([1.4, 1.3]), np.array([800.0, 900.0]), ["1", "2"])})


def test_save_figure_writes_matplotlibs_bytes_with_one_draw(tmp_path, monkeypatch):
    for number, build in enumerate(_figures()):
        expected = io.BytesIO()
        reference = build()
        reference.savefig(expected, format="png", metadata={"Software": None})
        plt.close(reference)

        figure = build()
        draws = []
        original = type(figure).draw

        def counting_draw(self, renderer):
            draws.append(renderer)
            return original(self, renderer)

        monkeypatch.setattr(type(figure), "draw", counting_draw)
        path = tmp_path / f"figure_{number}.png"
        save_figure(figure, path)
        monkeypatch.undo()
        assert len(draws) == 1
        assert path.read_bytes() == expected.getvalue()
