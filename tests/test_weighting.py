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


# --- ISO 2631-1 Wk, BS 6841 Wb, a_w and the Annex C reactions ---------------------------------------------------------

from pathlib import Path  # noqa: E402

import pandas as pd  # noqa: E402

from qsusp.weighting import (WB, WK, comfort_reaction, w2_amplitude, wb, weighted_rms,  # noqa: E402
                             wk)

TABULATED = Path(__file__).resolve().parents[1] / "workflow/resources/standards/weighting_values.csv"


def test_wk_matches_the_standards_table_to_half_a_percent():
    table = pd.read_csv(TABULATED, comment="#")
    k = table[table["weighting"] == "wk"]
    assert len(k) >= 18
    np.testing.assert_allclose(wk(k["f_hz"].to_numpy()), k["w"].to_numpy(), rtol=5e-3)
    # the examples
    assert wk([1.0, 4.0, 8.0]) == pytest.approx([0.482, 0.967, 1.036], rel=5e-3)


def test_wb_matches_the_iso_8041_reference_value():
    table = pd.read_csv(TABULATED, comment="#")
    b = table[table["weighting"] == "wb"].iloc[0]
    assert wb(b["f_hz"]) == pytest.approx(b["w"], rel=5e-3)
    # BS 6841 Wb peaks higher and later than Wk (f4 16 Hz instead of 12.5 Hz)
    assert wb(16.0) > wk(16.0)


def test_filter_limits():
    # well inside the band the band limits are 1; the upward step goes from (f5/f6)^2 to 1
    f5, f6 = WK.f5, WK.f6
    assert abs(WK.response(1e-6 * np.ones(1)))[0] < 1e-6  # high pass
    step_low = WK(np.array([0.001]))[0] / abs(1 / (1 + np.sqrt(2) * 0.4 / 0.001j + (0.4 / 0.001j) ** 2))
    assert step_low == pytest.approx((f5 / f6) ** 2, rel=1e-3)
    assert WB.gain == 1.024
    with pytest.raises(ValueError):
        wk([0.0])


def test_w2_amplitude_is_the_root_of_the_thesis_weight():
    f = np.array([1.0, 4.0, 6.0, 16.0])
    assert w2_amplitude(f) ** 2 == pytest.approx(comfort_weighting(f))


def test_weighted_rms_of_a_flat_spectrum():
    f = np.linspace(1.0, 2.0, 201)
    assert weighted_rms(f, np.full(f.size, 2.0), lambda f: np.ones_like(f)) == pytest.approx(np.sqrt(2.0))
    assert weighted_rms(f, np.ones((3, f.size)), lambda f: 2 * np.ones_like(f)) == pytest.approx(np.full(3, 2.0))


def test_comfort_reactions_of_annex_c():
    assert comfort_reaction(0.2) == "not uncomfortable"
    assert comfort_reaction(0.315) == "a little uncomfortable"
    assert list(comfort_reaction([0.4, 0.6, 1.0, 1.5, 2.5])) == [
        "a little uncomfortable", "fairly uncomfortable", "uncomfortable", "very uncomfortable",
        "extremely uncomfortable"]
    with pytest.raises(ValueError):
        comfort_reaction(-1.0)
