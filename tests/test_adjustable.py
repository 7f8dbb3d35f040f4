"""Tests of qsusp.adjustable: damping optima, working-space-limited settings and the appendix strategies."""

import numpy as np
import pytest

from qsusp import Band, Road
from qsusp.adjustable import appendix_setup, best_damping, limited_damping, setting, switched_stiffness
from qsusp.errors import InfeasibleDesignError
from qsusp.identification import quarter_car

VEHICLE = quarter_car([340.7, 44.87, 192500.0, 100.0], name="appendix vehicle")
BAND = Band(0.25, 15.0, 0.025)
DAMPING = (20.0, 20000.0)  # the config's adjustable.damping_interval
A, B, C = Road(0.5e-6, 2.5, 31.11), Road(5.0e-6, 2.5, 20.0), Road(30e-6, 2.5, 13.33)


def test_best_damping_is_a_minimum_and_road_independent():
    on_a = best_damping(VEHICLE, 21000.0, A, BAND, "rcp", DAMPING)
    on_c = best_damping(VEHICLE, 21000.0, C, BAND, "rcp", DAMPING)
    assert on_c.cs == pytest.approx(on_a.cs, rel=1e-4)
    # r.m.s. values scale with sqrt(B1 U^1.5)
    scale = np.sqrt(C.roughness * C.speed**1.5 / (A.roughness * A.speed**1.5))
    assert on_c.rcp == pytest.approx(scale * on_a.rcp, rel=1e-9)
    for factor in (0.9, 1.1):
        assert setting(VEHICLE, 21000.0, factor * on_a.cs, A, BAND).rcp > on_a.rcp


def test_best_damping_on_the_search_limit_raises():
    with pytest.raises(InfeasibleDesignError, match="Ks=21000"):
        best_damping(VEHICLE, 21000.0, A, BAND, "rcp", cs_range=(50.0, 300.0))
    with pytest.raises(ValueError):
        best_damping(VEHICLE, 21000.0, A, BAND, "sws", DAMPING)


def test_limited_damping_uses_exactly_the_limit_when_needed():
    free = limited_damping(VEHICLE, 10500.0, A, BAND, 0.04, "rcp", DAMPING)
    assert not free.limited and free.sws < 0.04
    tight = limited_damping(VEHICLE, 10500.0, B, BAND, 0.04, "rcp", DAMPING)
    assert tight.limited and tight.sws == pytest.approx(0.04, rel=1e-8) and tight.cs > free.cs


def test_fig_a_8_optima_match_the_text():
    comfort = best_damping(VEHICLE, 21000.0, A, BAND, "rcp", DAMPING)
    tyre = best_damping(VEHICLE, 21000.0, A, BAND, "dtl", DAMPING)
    assert comfort.cs == pytest.approx(950.0, rel=0.03)     # "about 950 Ns/m"
    assert comfort.sws_cm == pytest.approx(1.68, rel=0.02)  # "SWS = 1.68 cm"
    assert tyre.cs == pytest.approx(2050.0, rel=0.01)       # "about 2050 Ns/m"


def test_switched_stiffness_strategy_under_condition_b():
    standard = setting(VEHICLE, 21000.0, 1072.5, B, BAND)
    assert standard.sws_cm == pytest.approx(3.571, rel=0.002)  # Table A.2
    switched = switched_stiffness(VEHICLE, [21000.0, 10500.0], B, BAND, 0.04, DAMPING)
    assert switched.ks == 10500.0 and switched.limited
    assert switched.rcp / standard.rcp == pytest.approx(0.75, abs=0.01)  # "about 75 % of the standard"


def test_appendix_setup_from_a_config_section():
    section = {"vehicle": {"body_mass": 340.7, "wheel_mass": 44.87, "tyre_stiffness": 192500.0, "tyre_damping": 100.0},
               "band": {"f_min": 0.25, "f_max": 15.0, "df": 0.025}, "exponent": 2.5, "sws_limit_cm": 4.0,
               "conditions": {"a": {"roughness": 0.5e-6, "speed": 31.11}}, "cs_bracket": [10.0, 1e5],
               "damping_interval": list(DAMPING)}
    setup = appendix_setup(section)
    assert setup.vehicle == VEHICLE and setup.band == BAND and setup.roads == {"a": A}
    assert setup.sws_limit == pytest.approx(0.04)
    assert setup.cs_bracket == (10.0, 1e5) and setup.damping_interval == DAMPING
