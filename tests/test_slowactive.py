"""Tests of the slow-active model (eq 7.1-7.3) and its optimisation problem (eq 7.4-7.6)."""

from pathlib import Path

import numpy as np
import pytest
from scipy import linalg

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp.io import read_thesis_table
from qsusp.linear import frequency_response, is_stable
from qsusp.slowactive import (
    LAW_FORMS,
    PLANT_STATES,
    filter_response,
    hac_noise_intensity,
    hac_road_rate,
    law_settings,
    optimal_law,
    optimal_laws_over_cutoff,
    slow_active,
    slow_active_problem,
)
from qsusp.optimal import limited_state_cost
from qsusp.search import slowactive_design_for_targets

TABLE_7_1 = Path(__file__).resolve().parents[1] / "workflow/resources/thesis/table_7_1.csv"
VEHICLE = QuarterCar(250.0, 50.0, 120000.0)
ROAD = Road(3.14e-6, 2.5, 20.0)
BAND = Band(0.25, 15.0, 0.25)
GAINS = ["k1", "k2", "k3", "k4"]
ZETA = 0.707  # the config's slowactive.filter_damping
#: Unit noise and demand weight (the index's scale; the laws do not depend on the noise intensity).
PROBLEM = {"noise_intensity": 1.0, "control_weight": 1.0, "filter_damping": ZETA}
#: PROBLEM and the optimiser settings (the config's slowactive.gtol and gain_scale).
LAW = {**PROBLEM, "gtol": 1e-7, "gain_scale": 0.1}


@pytest.fixture(scope="module")
def table():
    return read_thesis_table(TABLE_7_1)


def _published(table, sign=1.0):
    model = slow_active(VEHICLE, table["ks"].to_numpy(), table["cs"].to_numpy(), sign * table[GAINS].to_numpy(), 4.0, ZETA)
    return model, evaluate(model, ROAD, BAND, require_stable=False)


def test_table_7_1_reproduces_from_printed_gains(table):
    _, m = _published(table)
    assert np.all(np.abs(m.rcp / table["rcp"] - 1) < 0.03)
    assert np.all(np.abs(m.dtl / table["dtl_n"] - 1) < 0.03)
    sws = m.sws_cm / table["sws_cm"] - 1
    c1 = ((table["group"] == "c") & (table["no"] == 1)).to_numpy()
    assert np.all(np.abs(sws[~c1]) < 0.04)
    # Erratum: row c1's printed gains give 2.25 cm, not the group's 2.5 cm (the rounding of the gains moves it
    # by less than 0.01 cm); its RCP and DTL still agree.
    assert 2.2 < m.sws_cm[c1][0] < 2.3


def test_printed_sign_of_eq_7_3_does_not_reproduce(table):
    # Eq 7.3 as printed (-Ks (x1 - x2 + u') on the wheel) is this model with the demand negated.
    model, m = _published(table, sign=-1.0)
    stable = is_stable(model)
    assert np.sum(~stable) >= 3
    assert np.max(np.abs(m.dtl[stable] / table["dtl_n"][stable] - 1)) > 0.3


def test_zero_gains_is_the_passive_system():
    ks, cs = np.array([16000.0, 4000.0]), np.array([800.0, 1200.0])
    m = evaluate(slow_active(VEHICLE, ks, cs, np.zeros(4), np.array([[0.5], [4.0], [30.0]]), ZETA), ROAD, BAND)
    p = evaluate(two_mass(VEHICLE, ks, cs), ROAD, BAND)
    for got, want in ((m.rcp, p.rcp), (m.dtl, p.dtl), (m.sws, p.sws)):
        np.testing.assert_allclose(got, np.broadcast_to(want, got.shape), rtol=1e-10)


def test_vanishing_bandwidth_tends_to_passive():
    gains = np.array([0.021, 0.017, -0.011, 0.091])
    p = evaluate(two_mass(VEHICLE, 16000.0, 1600.0), ROAD, BAND)
    near = evaluate(slow_active(VEHICLE, 16000.0, 1600.0, gains, 1e-3, ZETA), ROAD, BAND)
    far = evaluate(slow_active(VEHICLE, 16000.0, 1600.0, gains, 4.0, ZETA), ROAD, BAND)
    np.testing.assert_allclose([near.rcp, near.dtl, near.sws], [p.rcp, p.dtl, p.sws], rtol=1e-4)
    assert abs(far.sws / p.sws - 1) > 0.2


def test_wide_bandwidth_tends_to_the_constrained_active_system():
    # With u' = u the series actuator applies the force -Ks u to the body: the two-mass active law -Ks * gains.
    ks, cs, gains = 10000.0, 1260.0, np.array([0.025, 0.017, -0.141, 0.223])
    f = BAND.frequencies
    active = frequency_response(two_mass(VEHICLE, ks, cs, gains=-ks * gains), f)
    slow = frequency_response(slow_active(VEHICLE, ks, cs, gains, 3000.0, ZETA), f)
    np.testing.assert_allclose(np.abs(slow), np.abs(active), rtol=5e-3)
    assert np.max(np.abs(np.abs(frequency_response(slow_active(VEHICLE, ks, cs, gains, 4.0, ZETA), f)) / np.abs(active) - 1)) > 0.1


def test_filter_response():
    f = np.array([1e-4, 4.0, 400.0])
    h = filter_response(f, 4.0, ZETA)
    assert abs(h[0] - 1) < 1e-4
    assert np.isclose(abs(h[1]), 1 / (2 * 0.707)) and np.isclose(np.angle(h[1]), -np.pi / 2)
    assert np.isclose(abs(h[2]), 1e-4, rtol=1e-3)  # -40 dB/decade
    assert filter_response(f, np.array([1.0, 2.0, 4.0]), ZETA).shape == (3, 3)


def test_batch_over_designs_and_cutoffs(table):
    fc = np.array([1.0, 4.0, 10.0])[:, None]
    model = slow_active(VEHICLE, table["ks"].to_numpy(), table["cs"].to_numpy(), table[GAINS].to_numpy(), fc, ZETA)
    assert model.batch_shape == (3, len(table))
    m = evaluate(model, ROAD, BAND)
    single = evaluate(model.design((1, 4)), ROAD, BAND)
    assert np.isclose(m.rcp[1, 4], single.rcp)


def test_zero_cutoff_is_refused():
    with pytest.raises(ValueError, match="cut-off"):
        slow_active(VEHICLE, 16000.0, 800.0, np.zeros(4), 0.0, ZETA)


def test_problem_matrices_match_the_model():
    gains = np.array([0.024, 0.02, 0.0, 0.1])
    problem = slow_active_problem(VEHICLE, 10000.0, 950.0, 4.0, (1e9, 1e8, 1.0), hac_road_rate(0.005, 20), **PROBLEM)
    model = slow_active(VEHICLE, 10000.0, 950.0, gains, 4.0, ZETA)
    closed = problem.closed_loop(gains)
    n = len(PLANT_STATES)
    np.testing.assert_allclose(closed[:n, :n], model.A, atol=1e-12)
    np.testing.assert_allclose(problem.Cz[2, :n], VEHICLE.body_mass * model.C[0], atol=1e-9)
    assert problem.A[n, n] == -hac_road_rate(0.005, 20)
    assert problem.M.shape == (4, n + 1) and problem.B[PLANT_STATES.index("x5_dot"), 0] == 1.0


@pytest.mark.slow
def test_problem_covariance_equals_frequency_domain_integral():
    # The Lyapunov covariance of z = Cz x under eq 7.4's road equals the integral of the model's output spectra
    # under the same road, one-sided in Hz: S(f) = 2 V / ((2 pi f)^2 + a^2).
    gains = np.array([0.024, 0.02, 0.0, 0.1])
    a, B, U = 2.0, 1e-6, 20.0
    V = hac_noise_intensity(B, U)
    problem = slow_active_problem(VEHICLE, 10000.0, 950.0, 4.0, (1.0, 1.0, 1.0), a, **{**PROBLEM, "noise_intensity": V})
    P = linalg.solve_continuous_lyapunov(problem.closed_loop(gains), -problem.V)
    z_cov = np.diag(problem.Cz @ P @ problem.Cz.T)
    f = np.geomspace(1e-4, 2e3, 200001)
    h = frequency_response(slow_active(VEHICLE, 10000.0, 950.0, gains, 4.0, ZETA), f)
    road_psd = 2 * V / ((2 * np.pi * f) ** 2 + a**2)
    ms = np.trapezoid(np.abs(h) ** 2 * road_psd[:, None], f, axis=0)
    want = [ms[1] / VEHICLE.tyre_stiffness**2, ms[2], VEHICLE.body_mass**2 * ms[0]]
    np.testing.assert_allclose(z_cov, want, rtol=2e-3)
    # and V reproduces Hac's wavenumber spectrum: variance B pi / (2 alpha) with alpha = a / (2 pi U)
    alpha = a / (2 * np.pi * U)
    assert np.isclose(P[-1, -1], B * np.pi / (2 * alpha))


def test_problem_rejects_bad_inputs():
    with pytest.raises(ValueError, match="road_rate"):
        slow_active_problem(VEHICLE, 10000.0, 950.0, 4.0, (1, 1, 1), 0.0, **PROBLEM)
    with pytest.raises(ValueError, match="weights"):
        slow_active_problem(VEHICLE, 10000.0, 950.0, 4.0, (1, -1, 1), 1.0, **PROBLEM)


RATE = hac_road_rate(0.005, 20.0)


def _cost(ks, cs, fc, weights, gains):
    p = slow_active_problem(VEHICLE, ks, cs, fc, weights, RATE, **PROBLEM)
    return limited_state_cost(p.A, p.B, p.M, -np.reshape(gains, (1, 4)), p.cost_matrix, p.R, p.V)[0]


def test_optimal_law_is_a_stable_local_minimum_of_its_form():
    weights = (np.exp(20.0), np.exp(20.0), 1.0)
    law = optimal_law(VEHICLE, 10000.0, 1260.0, 4.0, weights, RATE, **LAW)
    assert law.converged and law.relative_grad <= 1e-7
    assert law.gains[0] == law.gains[1]
    p = slow_active_problem(VEHICLE, 10000.0, 1260.0, 4.0, weights, RATE, **PROBLEM)
    assert np.all(np.linalg.eigvals(p.closed_loop(law.gains)).real < 0)
    J0 = _cost(10000.0, 1260.0, 4.0, weights, law.gains)
    rng = np.random.default_rng(5)
    for _ in range(5):
        step = LAW_FORMS["equal_displacement"][:, 0].T @ rng.normal(scale=2e-3, size=3)
        assert _cost(10000.0, 1260.0, 4.0, weights, law.gains + step) > J0
    # and it beats the passive system (zero gains) under its own index
    assert J0 < _cost(10000.0, 1260.0, 4.0, weights, np.zeros(4))


def test_free_gains_run_to_the_spring_cancelling_boundary():
    # Finding: with four free gains the index falls towards Ks1 = -Ks2 = 1, where the actuator cancels the series
    # spring statically and the closed loop has a pole at the origin; the equal-displacement form stays inside.
    weights = (np.exp(20.0), np.exp(22.0), 1.0)
    free = optimal_law(VEHICLE, 10000.0, 1260.0, 4.0, weights, RATE, form="free", **LAW)
    assert abs(free.gains[0] - 1) < 1e-3 and abs(free.gains[1] + 1) < 1e-3
    p = slow_active_problem(VEHICLE, 10000.0, 1260.0, 4.0, weights, RATE, **PROBLEM)
    assert np.max(np.linalg.eigvals(p.closed_loop(free.gains)).real) > -1e-3
    equal = optimal_law(VEHICLE, 10000.0, 1260.0, 4.0, weights, RATE, **LAW)
    assert equal.converged and abs(equal.gains[0]) < 0.1


def test_start_outside_the_form_is_refused():
    with pytest.raises(ValueError, match="form"):
        optimal_law(VEHICLE, 10000.0, 1260.0, 4.0, (1e9, 1e9, 1.0), RATE, start=[0.01, 0.02, 0.0, 0.0],
                    **{**LAW, "gtol": 1e-8})


def test_warm_started_cutoff_sweep_matches_cold_starts():
    weights = (np.exp(18.0), np.exp(20.0), 1.0)
    laws = optimal_laws_over_cutoff(VEHICLE, 16000.0, 800.0, [2.0, 4.0, 8.0], weights, RATE, **LAW)
    for law in laws:
        cold = optimal_law(VEHICLE, 16000.0, 800.0, law.fc, weights, RATE, **LAW)
        np.testing.assert_allclose(law.gains, cold.gains, atol=1e-4)
    with pytest.raises(ValueError, match="increasing"):
        optimal_laws_over_cutoff(VEHICLE, 16000.0, 800.0, [4.0, 2.0], weights, RATE, **LAW)


@pytest.mark.slow
def test_design_for_row_b1_meets_both_targets_and_the_published_rcp(table):
    row = table[(table["group"] == "b") & (table["no"] == 1)].iloc[0]
    grid = np.arange(10.0, 31.0, 4.0)
    d = slowactive_design_for_targets(VEHICLE, row["ks"], row["cs"], 4.0, row["sws_cm"] / 100, row["dtl_n"], ROAD, BAND, RATE,
                           grid, grid, q3=1.0, rtol=1e-6, diff_step=1e-5, **LAW)
    assert d.both_met
    assert abs(d.sws / (row["sws_cm"] / 100) - 1) < 1e-5 and abs(d.dtl / row["dtl_n"] - 1) < 1e-5
    assert abs(d.rcp / row["rcp"] - 1) < 0.01
    assert d.law.gains[0] == d.law.gains[1] and d.lines.shape == (grid.size, 5)


def test_law_settings_from_a_config_section():
    section = {"road_alpha": 0.005, "control_weight": 1.0, "law_form": "free", "gtol": 1e-7, "filter_damping": 0.707,
               "gain_scale": 0.1}
    opts = law_settings(section, {"roughness": 3.14e-6, "speed": 20.0})
    assert np.isclose(opts["road_rate"], 2 * np.pi * 20 * 0.005)
    assert np.isclose(opts["noise_intensity"], 2 * np.pi**2 * 3.14e-6 * 20)
    assert opts["form"] == "free" and opts["gtol"] == 1e-7
    with pytest.raises(ValueError, match="law form"):
        optimal_law(VEHICLE, 10000.0, 1260.0, 4.0, (1e9, 1e9, 1.0), **dict(opts, form="bogus"))
