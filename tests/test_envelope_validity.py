"""Tyre contact, Rice's strike rate, Gaussian profiles, homogeneity and counted statistics of the envelope."""

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp import envelope as env
from qsusp.road import gaussian_profiles, road_profiles
from qsusp.semiactive import always_on_model, semiactive_law, simulate
from qsusp.weighting import wk

CAR = QuarterCar(250.0, 50.0, 120000.0)  # the thesis car (config.yaml vehicle)
BAND = Band(0.25, 15.0, 0.25)
SIMULATION = {"lag": "gate", "time_constant": 9.764e-3, "substeps": 1, "transient": 2.0}


def test_lift_probability_is_the_lower_gaussian_tail():
    static = env.static_wheel_load(CAR)
    assert static == pytest.approx(300.0 * 9.80665)
    assert env.lift_probability(static / 3.0, static) == pytest.approx(0.0013499, rel=1e-4)  # 3 sigma, one side
    assert env.lift_probability(static, static) == pytest.approx(0.158655, rel=1e-5)


def test_rice_rate_matches_the_crossings_of_a_sampled_gaussian_process():
    # a narrow-band-free process: the Gaussian profile itself, |y| crossing a level
    fs, period = 512.0, 512 * 64
    road = Road(3.14e-6, 2.5, 20.0)
    y = gaussian_profiles(road, BAND, fs, period, period, 12, seed=5)
    f = np.arange(1, period // 2) * fs / period
    f = f[(f >= BAND.f_min) & (f <= BAND.f_max)]
    sigma = np.sqrt(np.sum(road.psd(f)) * fs / period)
    rate = np.sqrt(np.sum((2 * np.pi * f) ** 2 * road.psd(f)) * fs / period)
    level = 2.0 * sigma
    above = np.abs(y) > level
    counted = np.sum(above[:, 1:] & ~above[:, :-1]) / (y.size / fs) / 20.0 * 1000.0  # per km at 20 m/s
    assert env.strike_rate(sigma, rate, level, 20.0) == pytest.approx(counted, rel=0.08)


def test_gaussian_profiles_have_the_band_variance_and_gaussian_tails():
    fs, period = 512.0, 512 * 32
    road = Road(3.14e-6, 2.5, 20.0)
    y = gaussian_profiles(road, BAND, fs, period, period + 1024, 20, seed=1)
    assert np.allclose(y[:, period:], y[:, :1024])  # it repeats with the period (exact interpolation)
    f = np.arange(1, period // 2) * fs / period
    f = f[(f >= BAND.f_min) & (f <= BAND.f_max)]
    variance = np.sum(road.psd(f)) * fs / period
    z = y[:, :period] / np.sqrt(variance)
    assert np.var(z) == pytest.approx(1.0, abs=0.1)
    kurtosis = np.mean(z**4) / np.mean(z**2) ** 2
    assert kurtosis == pytest.approx(3.0, abs=0.25)
    # the fixed-amplitude sine sum of eq 3.3 is lighter-tailed
    sine = road_profiles(road, BAND, np.arange(period) / fs, 20, seed=1)
    assert np.mean(sine**4) / np.mean(sine**2) ** 2 < kurtosis - 0.2


def test_spectrum_shapes_and_repeated_conditions():
    roads, names = env.envelope_roads(["A", "B"], [10.0, 20.0, 40.0], Road(3.14e-6, 2.5, 20.0))
    groups = env.spectrum_shapes(roads)
    assert [g[0] for g in groups] == [2.0, 2.5] and sum(g[1].size for g in groups) == 9
    # the factor times the reference level gives back each condition's spectrum
    f = BAND.frequencies
    psd = roads.psd(f).reshape(9, -1)
    for n1, index, factor, level in groups:
        assert np.allclose(psd[index], factor[:, None] ** 2 * Road(level, n1, 1.0).psd(f)[None], rtol=1e-12)
    assert env.repeated_conditions(roads, names, [10.0, 20.0, 40.0]) == [(("B", 10.0), ("A", 40.0))]
    fine, names = env.envelope_roads(["A", "B"], [10.0, 20.0, 35.0])
    assert env.repeated_conditions(fine, names, [10.0, 20.0, 35.0]) == []


def test_counted_probabilities_of_an_always_on_law_match_the_gaussian_values():
    # switching off, the law is linear: its counted p_travel and p_lift (Gaussian profiles) must agree with the
    # exact Gaussian values of its linear model within the stated 95 % interval (three half-widths for safety)
    law = semiactive_law(np.array([[16000.0, -4000.0, 1500.0, -1200.0]]), "limited_state")
    model = always_on_model(CAR, law, SIMULATION["lag"], SIMULATION["time_constant"])
    road = Road(3.14e-6, 2.5, 20.0) 
    exact = evaluate(model, road, BAND, sws_rate=True)
    fs, period = 512.0, 512 * 16
    profiles = gaussian_profiles(road, BAND, fs, period, 1024 + period, 12, seed=3)
    factors = np.array([1.0, 2.0])  # the same law on the road and on four times its spectrum
    travel = 2.5 * float(exact.sws[0])
    static = env.static_wheel_load(CAR)
    counted = env.history_statistics(CAR, law, profiles, fs, SIMULATION | {"switching": False}, factors, travel,
                                     static, np.array([20.0, 20.0]))
    gauss_travel = env.travel_probability(exact.sws[0] * factors, travel)
    gauss_lift = env.lift_probability(exact.dtl[0] * factors, static)
    assert np.all(np.abs(counted["p_travel"][0] - gauss_travel) <= 3 * counted["p_travel_ci"][0])
    assert np.all(np.abs(counted["p_lift"][0] - gauss_lift) <= 3 * counted["p_lift_ci"][0] + 1e-4)
    assert np.all(counted["p_travel_ci"][0] > 0)
    rice = env.strike_rate(exact.sws[0] * factors, exact.sws_rate[0] * factors, travel, 20.0)
    assert counted["strikes_per_km"][0] == pytest.approx(rice, rel=0.2)


def test_semiactive_envelope_equals_a_direct_simulation_of_each_condition():
    # the study simulates one reference road per spectrum shape and scales; a condition simulated directly agrees
    sys_ = env.semiactive_system("s", CAR, [10555, -9111, 911, -2178], "limited_state",
                                 [[12000, -10000, 1189, -2000], [9333, -9333, 689, -2567]])
    roads, names = env.envelope_roads(["C", "E"], [10.0, 30.0], Road(3.14e-6, 2.5, 20.0))
    settings = {"n_profiles": 2, "duration": 6.0, "sample_rate": 512.0, "seed": 1}
    statistics = {"n_profiles": 3, "duration": 4.0, "seed": 2}
    (out,), lanes = env.semiactive_envelope([sys_], roads, BAND, settings, statistics, SIMULATION, 0.025, 0.075)
    assert lanes["spectrum_shapes"] == 2 and lanes["simulated_lanes"] == 3 * 2 * 2
    t = np.arange(3072) / 512.0
    for r, j in ((1, 1), (2, 0)):
        road = Road(float(roads.roughness[r, j]), float(roads.exponent[r, j]), float(roads.speed[r, j]))
        direct = simulate(CAR, sys_.candidates, road_profiles(road, BAND, t, 2, 1), 512.0, band=BAND, aw_weighting=wk,
                          **SIMULATION)
        for k in ("rcp", "dtl", "sws", "aw"):
            assert out["candidates"][k][:, r, j] == pytest.approx(getattr(direct.metrics, k), rel=1e-9)
    assert np.all((out["fixed"]["p_lift"] >= 0) & (out["fixed"]["p_lift_ci"] > 0))
    assert out["fixed"]["p_travel"][1, 1] > out["fixed"]["p_travel"][0, 0]


def test_envelope_records_flag_contact():
    system = env.passive_system("p", CAR, 16000.0, 1200.0, [0.2, 0.4])
    roads, names = env.envelope_roads(["A", "H"], [20.0])
    m = env.linear_fixed([system], roads, BAND)
    metrics = {k: getattr(m, k)[0] for k in ("rcp", "dtl", "sws", "aw", "sws_rate")}
    metrics |= env.linear_probabilities(metrics, system.static_load, 0.075, 20.0)
    rows = env.envelope_records(system, "fixed", metrics, names, [20.0], 0.0013499, lambda a: "x")
    assert [r["contact_ok"] for r in rows] == [True, False]
    assert list(rows[0]) == env.ENVELOPE_COLUMNS and rows[0]["p_travel_ci"] == 0.0


def test_linear_candidates_by_homogeneity_equal_a_direct_evaluation():
    system = env.passive_system("p", CAR, 16000.0, 1200.0, [0.1, 0.4, 3.0], fn_hz=[0.9, 1.4])
    roads, _ = env.envelope_roads(["A", "D"], [10.0, 35.0], Road(3.14e-6, 2.5, 20.0))
    lines = env.linear_frequencies(Band(0.05, 80.0, 0.05), 300)
    fast = env.candidate_metrics(system, roads, lines)
    direct = evaluate(system.candidates, roads, lines, aw_weighting=wk, sws_rate=True)
    for key in ("rcp", "dtl", "sws", "aw", "sws_rate"):  # (the candidates' response is the modal one)
        assert fast[key] == pytest.approx(getattr(direct, key), rel=1e-8)


def test_modal_response_equals_the_solved_one_and_falls_back_where_a_is_defective():
    from qsusp.linear import LinearModel, frequency_response
    models = two_mass(CAR, np.array([12000.0, 16000.0, 30000.0]), np.array([300.0, 1200.0, 8000.0]))
    f = np.geomspace(0.05, 80.0, 200)
    assert np.allclose(frequency_response(models, f, "modal"), frequency_response(models, f), rtol=1e-9, atol=0)
    jordan = LinearModel(np.array([[[-1.0, 1.0], [0.0, -1.0]], [[-2.0, 0.0], [0.0, -3.0]]]),
                         np.array([[0.0, 0.0], [1.0, 0.0]]), np.eye(3, 2), np.zeros((3, 2)), name="jordan")
    assert np.allclose(frequency_response(jordan, f, "modal"), frequency_response(jordan, f), rtol=1e-12, atol=1e-15)


def test_semiactive_systems_batched_together_give_what_each_gives_alone():
    a = env.semiactive_system("a", CAR, [10555, -9111, 911, -2178], "limited_state", [[12000, -10000, 1189, -2000]])
    b = env.semiactive_system("b", CAR, [9333, -9333, 689, -2567], "limited_state",
                              [[12000, -10000, 1189, -2000], [10555, -9111, 911, -2178]])
    roads, _ = env.envelope_roads(["C", "E"], [10.0, 30.0], Road(3.14e-6, 2.5, 20.0))
    settings = {"n_profiles": 2, "duration": 6.0, "sample_rate": 512.0, "seed": 1}
    statistics = {"n_profiles": 3, "duration": 4.0, "seed": 2}
    both, _ = env.semiactive_envelope([a, b], roads, BAND, settings, statistics, SIMULATION, 0.025, 0.075)
    alone, _ = env.semiactive_envelope([b], roads, BAND, settings, statistics, SIMULATION, 0.025, 0.075)
    for part in ("fixed", "adaptive"):
        for key in ("rcp", "aw", "p_travel", "p_travel_ci", "p_lift", "p_lift_ci", "strikes_per_km"):
            assert both[1][part][key] == pytest.approx(alone[0][part][key], rel=1e-12)
