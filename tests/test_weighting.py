import numpy as np
import pytest

from qsusp.weighting import comfort_weighting


def test_pieces_of_fig_3_2():
    assert comfort_weighting([1.0, 2.0, 4.0, 6.0, 8.0, 16.0]) == pytest.approx([1 / 8, 0.25, 0.5, 0.5, 0.5, 32 / 256])


def test_continuous_at_the_breaks():
    for f in (4.0, 8.0):
        below, above = comfort_weighting([f - 1e-9, f + 1e-9])
        assert below == pytest.approx(above, rel=1e-6)


def test_rejects_non_positive_frequency():
    with pytest.raises(ValueError):
        comfort_weighting(np.array([0.0, 1.0]))
