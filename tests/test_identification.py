"""Tests of qsusp.identification: generic least squares, residuals, and the appendix vehicle of Table A.1."""

from pathlib import Path

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road
from qsusp.identification import (VEHICLE_PARAMETERS, Hint, PassiveObservations, hint_residuals, identify,
                                  identify_candidates, passive_metrics, passive_residuals, quarter_car,
                                  rounding_sigma, vehicle_residual)
from qsusp.io import read_thesis_table

THESIS = Path(__file__).resolve().parents[1] / "workflow" / "resources" / "thesis"
CONDITIONS = {"a": Road(0.5e-6, 2.5, 31.11), "b": Road(5.0e-6, 2.5, 20.0), "c": Road(30e-6, 2.5, 13.33)}
HINTS = [Hint(2490, 261, 0.43, 0.14, 0.005, 0.005), Hint(5094, 1054, 0.615, 0.4, 0.0005, 0.05),
         Hint(16419, 2679, 1.1, 0.57, 0.05, 0.005)]


def test_identify_recovers_power_law_exactly():
    x = np.linspace(1.0, 5.0, 9)
    y = 3.0 * x**1.7
    result = identify(lambda p: np.log(p[0] * x ** p[1] / y), [1.0, 1.0], ["a", "b"])
    assert result.success
    np.testing.assert_allclose(result.values, [3.0, 1.7], rtol=1e-8)
    assert result.cost < 1e-20
    assert result.dof == 7
    assert result.as_dict() == pytest.approx({"a": 3.0, "b": 1.7})


def test_identify_standard_error_of_a_mean():
    # residual (p - y_i) / s: the estimate is the mean and its standard error s_hat / sqrt(n)
    y = np.array([9.0, 10.0, 11.0, 12.0, 8.0])
    result = identify(lambda p: p[0] - y, [5.0], ["m"])
    assert result.values[0] == pytest.approx(10.0, rel=1e-9)
    assert result.std_errors[0] == pytest.approx(np.std(y, ddof=1) / np.sqrt(y.size), rel=1e-6)


def test_identify_respects_bounds_and_rejects_bad_input():
    result = identify(lambda p: np.array([p[0] - 10.0]), [2.0], ["p"], lower=[1.0], upper=[4.0])
    assert result.values[0] == pytest.approx(4.0, rel=1e-6)
    with pytest.raises(ValueError):
        identify(lambda p: p, [-1.0], ["p"])
    with pytest.raises(ValueError):
        identify(lambda p: p, [1.0, 2.0], ["p"])


def test_rounding_sigma_is_half_a_last_digit():
    assert rounding_sigma(0.1834, 4) == pytest.approx(0.00005 / 0.1834)
    assert rounding_sigma(1052.0, 0) == pytest.approx(0.5 / 1052.0)
    assert rounding_sigma(1052.0, 0, floor=0.002) == pytest.approx(np.hypot(0.5 / 1052.0, 0.002))


def test_hint_residuals_vanish_at_the_matching_mass():
    ks, mb = 5000.0, 300.0
    fn = np.sqrt(ks / mb) / (2 * np.pi)
    cs = 2 * 0.3 * np.sqrt(ks * mb)
    np.testing.assert_allclose(hint_residuals(mb, [Hint(ks, cs, fn, 0.3, 0.01, 0.01)]), 0.0, atol=1e-12)
    assert hint_residuals(1.1 * mb, [Hint(ks, cs, fn, 0.3, 0.01, 0.01)])[0] < 0  # heavier body, lower fn


def _synthetic(vehicle, band):
    ks = np.array([3000.0, 8000.0, 20000.0, 5000.0, 15000.0])
    cs = np.array([300.0, 900.0, 1500.0, 2000.0, 400.0])
    roads = (CONDITIONS["a"],) * 3 + (CONDITIONS["c"],) * 2
    probe = PassiveObservations(ks, cs, roads, np.ones((5, 3)), np.ones((5, 3)))
    return PassiveObservations(ks, cs, roads, passive_metrics(vehicle, probe, band), np.full((5, 3), 1e-3))


def test_synthetic_vehicle_and_band_are_recovered():
    truth = QuarterCar(320.0, 40.0, 180000.0, 150.0)
    fine, coarse = Band(0.25, 15.0, 0.05), Band(0.25, 15.0, 0.25)
    observations = _synthetic(truth, fine)
    assert np.all(np.abs(passive_residuals(truth, observations, fine)) < 1e-9)
    fits, best = identify_candidates({"fine": vehicle_residual(observations, fine),
                                      "coarse": vehicle_residual(observations, coarse)},
                                     [300.0, 50.0, 150000.0, 50.0], VEHICLE_PARAMETERS)
    assert best == "fine"
    np.testing.assert_allclose(fits["fine"].values, [320.0, 40.0, 180000.0, 150.0], rtol=1e-5)
    assert fits["coarse"].cost > 1e3 * max(fits["fine"].cost, 1e-12)


def test_passive_observations_check_sizes():
    with pytest.raises(ValueError):
        PassiveObservations(np.ones(2), np.ones(2), (CONDITIONS["a"],), np.ones((2, 3)), np.ones((2, 3)))


def _table_a_1():
    t = read_thesis_table(THESIS / "table_a_1.csv")
    observed = np.stack([t["rcp"], t["dtl_n"], np.full(len(t), 0.04)], axis=-1)
    sigma = np.stack([rounding_sigma(t["rcp"], 4, 0.002), rounding_sigma(t["dtl_n"], 0, 0.002),
                      rounding_sigma(t["cs"], 0, 0.002)], axis=-1)
    roads = tuple(CONDITIONS[g] for g in t["group"])
    return PassiveObservations(t["ks"].to_numpy(), t["cs"].to_numpy(), roads, observed, sigma)


def test_table_a_1_identifies_the_appendix_vehicle_on_a_fine_band():
    observations = _table_a_1()
    fine = Band(0.25, 15.0, 0.025)
    result = identify(vehicle_residual(observations, fine, HINTS), [300.0, 40.0, 150000.0, 50.0], VEHICLE_PARAMETERS)
    mb, mw, kt, ct = result.values
    # the text's hints alone put mb near 341 kg (fn = 0.43 Hz at 2490 N/m, 0.615 Hz at 5094 N/m)
    assert mb == pytest.approx(340.7, abs=1.0)
    assert mw == pytest.approx(44.9, abs=0.5)
    assert kt == pytest.approx(192500.0, rel=0.01)
    assert ct == pytest.approx(100.0, abs=5.0)
    assert result.cost / result.dof < 1.0  # consistent with the printed rounding plus a 0.2 % floor
    worst = np.max(np.abs(np.log(passive_metrics(quarter_car(result.values), observations, fine)
                                 / observations.observed)))
    assert worst < 0.008  # every printed RCP, DTL and the 4 cm SWS within 0.8 %


def test_table_a_1_rejects_the_chapter_4_grid():
    observations = _table_a_1()
    start = [340.7, 44.87, 192500.0, 100.0]
    fine = identify(vehicle_residual(observations, Band(0.25, 15.0, 0.025)), start, VEHICLE_PARAMETERS)
    coarse = identify(vehicle_residual(observations, Band(0.25, 15.0, 0.25)), start, VEHICLE_PARAMETERS)
    assert coarse.cost > 100 * fine.cost
