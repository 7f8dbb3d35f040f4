"""The standard vehicle's damping fit (qsusp.adjustable.fit_standard_damping) recovers a known damping."""

import pytest

from qsusp.adjustable import fit_standard_damping, setting
from qsusp.identification import quarter_car
from qsusp.linear import Band
from qsusp.road import Road

VEHICLE = quarter_car([340.7, 44.87, 192500.0, 100.0], name="appendix vehicle")
BAND = Band(0.25, 15.0, 0.025)
ROAD = Road(0.5e-6, 2.5, 31.11)


def test_fit_recovers_the_damping_of_its_own_printed_row():
    truth = setting(VEHICLE, 21000.0, 1400.0, ROAD, BAND)
    printed = {"rcp": round(truth.rcp, 4), "dtl_n": round(truth.dtl), "sws_cm": round(truth.sws_cm, 3)}
    fit = fit_standard_damping(VEHICLE, 21000.0, ROAD, BAND, printed, cs_start=1000.0, fit_floor=1e-3)
    assert fit.cs == pytest.approx(1400.0, rel=0.01)
    assert fit.std_error > 0
    assert abs(fit.residual_pct).max() < 0.5  # rounding to the printed digits, no more
