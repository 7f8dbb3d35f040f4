import numpy as np
import pytest

from qsusp.road import (Road, frequency_psd, hac_wavenumber_psd, inverse_fft_profiles, random_phases,
                        sine_sum_profiles, two_slope_wavenumber_psd, wavenumber_psd)


def test_frequency_form_is_wavenumber_form_at_speed():
    # D(f) = D(nu = f/U) / U (eq 3.1 -> eq 3.2)
    f, speed = np.array([0.5, 2.0, 10.0]), 20.0
    assert frequency_psd(f, 3.14e-6, 2.5, speed) == pytest.approx(wavenumber_psd(f / speed, 3.14e-6, 2.5) / speed)
    assert Road(3.14e-6, 2.5, 20.0).psd(1.0) == pytest.approx(3.14e-6 * 20.0**1.5)


def test_two_slope_is_continuous_and_has_both_slopes():
    nu0 = 1 / (2 * np.pi)
    lo, hi = two_slope_wavenumber_psd([nu0 * (1 - 1e-9), nu0 * (1 + 1e-9)], 1e-6, 2.9, 2.1)
    assert lo == pytest.approx(hi, rel=1e-6)
    a, b = two_slope_wavenumber_psd([1.0, 2.0], 1e-6, 2.9, 2.1)
    assert np.log(a / b) / np.log(2.0) == pytest.approx(2.1)


def test_hac_spectrum_is_finite_at_zero_and_single_slope_two_far_out():
    assert hac_wavenumber_psd(0.0, 1e-6, 0.005) == pytest.approx(1e-6 / 0.005**2)
    assert hac_wavenumber_psd(10.0, 1e-6, 0.005) == pytest.approx(1e-6 / 100.0, rel=1e-6)


def test_sine_sum_mean_square_is_the_spectral_integral():
    # Over the 4 s common period of 0.25 Hz lines, the mean square of eq 3.3 is exactly sum D df.
    f = 0.25 * np.arange(1, 61)
    road = Road(3.14e-6, 2.5, 20.0)
    t = np.arange(2048) / 512.0
    y = sine_sum_profiles(t, f, road.psd(f), 0.25, random_phases(3, f.size, seed=1))
    assert y.shape == (3, 2048)
    assert np.mean(y**2, axis=1) == pytest.approx(np.full(3, np.sum(road.psd(f) * 0.25)), rel=1e-9)


def test_phases_are_seeded():
    assert np.array_equal(random_phases(5, 60, 7), random_phases(5, 60, 7))
    assert not np.array_equal(random_phases(5, 60, 7), random_phases(5, 60, 8))


def test_inverse_fft_matches_the_sine_sum_on_its_lines():
    n, fs = 2048, 512.0
    road = Road(3.14e-6, 2.5, 20.0)
    t, y = inverse_fft_profiles(n, fs, road.psd, 0.25, 15.0, phases_seed=3, n_profiles=2)
    bins = np.arange(n // 2 + 1) * fs / n
    phases = random_phases(2, bins.size, 3)
    lines = (bins >= 0.25) & (bins <= 15.0)
    expected = sine_sum_profiles(t, bins[lines], road.psd(bins[lines]), fs / n, phases[:, lines])
    assert y == pytest.approx(expected, abs=1e-12)


# --- ISO 8608 classes -----------------------------------------------------------------------------------------------

from qsusp import Band, QuarterCar, evaluate, two_mass  # noqa: E402
from qsusp.road import (ISO_CLASSES, gd_n0, iso_class_bounds, iso_class_of, iso_gd_n0, iso_road,  # noqa: E402
                        road_profiles)


def test_iso_class_means_and_bounds():
    assert iso_gd_n0(list(ISO_CLASSES)) == pytest.approx(
        np.array([16, 64, 256, 1024, 4096, 16384, 65536, 262144]) * 1e-6)
    assert iso_class_bounds("C") == pytest.approx((128e-6, 512e-6))
    # neighbouring classes share their bound
    assert iso_class_bounds("B")[1] == pytest.approx(iso_class_bounds("C")[0])
    assert [iso_class_of(iso_gd_n0(c)) for c in ISO_CLASSES] == list(ISO_CLASSES)
    assert iso_class_of(128e-6) == "C" and iso_class_of(127.9e-6) == "B"
    with pytest.raises(ValueError):
        iso_class_of(1.0)
    with pytest.raises(ValueError):
        iso_gd_n0("Z")


def test_thesis_road_in_iso_form_is_class_d():
    # Gd(n0) = B1 n0^-2.5 = 3.14e-6 * 10^2.5
    assert gd_n0(Road(3.14e-6, 2.5, 20.0)) == pytest.approx(3.14e-6 * 10**2.5)
    assert iso_class_of(gd_n0(Road(3.14e-6, 2.5, 20.0))) == "D"


def test_iso_road_is_the_single_slope_road_in_the_thesis_form():
    road = iso_road("C", 25.0)
    assert (road.exponent, road.speed) == (2.0, 25.0)
    assert road.roughness == pytest.approx(256e-6 * 0.1**2)
    # Gd(n) = Gd(n0) (n / n0)^-w at any wavenumber, and back to Gd(n0)
    n = np.array([0.05, 0.1, 1.0])
    assert wavenumber_psd(n, road.roughness, road.exponent) == pytest.approx(256e-6 * (n / 0.1) ** -2.0)
    assert gd_n0(road) == pytest.approx(256e-6)
    wavy = iso_road("C", 25.0, waviness=3.0)
    assert gd_n0(wavy) == pytest.approx(256e-6)


CAR = QuarterCar(250.0, 50.0, 120000.0)


@pytest.mark.slow
def test_iso_road_through_the_evaluator_matches_the_white_velocity_closed_form():
    # w = 2: white road velocity of one-sided PSD 4 pi^2 B1 U (intensity V = 2 pi^2 B1 U); Lyapunov closed forms of
    # the two-mass passive system (the same as tests/test_linear.py):
    #   E[sws^2] = V M / (2 cs), E[acc^2] = V (cs^2 kt + ks^2 M) / (2 cs mb^2),
    #   E[F^2] = V (cs^2 kt M^2 + ks^2 M^3 - 2 ks kt mb mw M + kt^2 mb^2 mw) / (2 cs mb^2), M = mb + mw
    road = iso_road("D", 20.0)
    mb, mw, kt, ks, cs = CAR.body_mass, CAR.wheel_mass, CAR.tyre_stiffness, 16000.0, 1500.0
    M, V = mb + mw, 2 * np.pi**2 * road.roughness * road.speed
    f = np.geomspace(1e-3, 3e3, 200001)
    m = evaluate(two_mass(CAR, ks, cs), road, f, aw_weighting=lambda f: np.ones_like(f))
    assert m.sws**2 == pytest.approx(V * M / (2 * cs), rel=5e-3)
    assert m.aw**2 == pytest.approx(V * (cs**2 * kt + ks**2 * M) / (2 * cs * mb**2), rel=5e-3)
    tyre = V * (cs**2 * kt * M**2 + ks**2 * M**3 - 2 * ks * kt * mb * mw * M + kt**2 * mb**2 * mw) / (2 * cs * mb**2)
    assert m.dtl**2 == pytest.approx(tyre, rel=5e-3)


def test_road_batch_broadcasts_against_designs_and_equals_one_road_at_a_time():
    roads = iso_road(np.array(["A", "C", "E"])[:, None], np.array([10.0, 30.0]))
    assert roads.batch_shape == (3, 2)
    model = two_mass(CAR, np.array([12000.0, 20000.0]), np.array([1000.0, 1400.0]))
    batch = evaluate(model, roads, Band(0.25, 15.0, 0.25))
    assert batch.rcp.shape == (2, 3, 2)
    for k, c in enumerate("ACE"):
        for j, u in enumerate((10.0, 30.0)):
            one = evaluate(model, iso_road(c, u), Band(0.25, 15.0, 0.25))
            assert batch.rcp[:, k, j] == pytest.approx(one.rcp, rel=1e-12)
            assert batch.sws[:, k, j] == pytest.approx(one.sws, rel=1e-12)


def test_four_times_gd_doubles_every_linear_rms_exactly():
    model = two_mass(CAR, np.array([8000.0, 16000.0, 30000.0]), np.array([600.0, 1200.0, 3000.0]))
    base = iso_road(np.array(["B", "D"])[:, None], np.array([15.0, 40.0]))
    rough = iso_road(None, base.speed, gd=4 * gd_n0(base))
    one = evaluate(model, base, Band(0.25, 15.0, 0.25), aw_weighting=np.sqrt)
    four = evaluate(model, rough, Band(0.25, 15.0, 0.25), aw_weighting=np.sqrt)
    for name in ("rcp", "dtl", "sws", "aw"):
        assert getattr(four, name) / getattr(one, name) == pytest.approx(2.0, rel=1e-12)


def test_road_profiles_are_seeded_and_scale_with_the_road():
    band, t = Band(0.25, 15.0, 0.25), np.arange(2048) / 512.0
    a = road_profiles(iso_road("B", 20.0), band, t, 3, seed=5)
    b = road_profiles(iso_road("D", 20.0), band, t, 3, seed=5)
    assert b == pytest.approx(4.0 * a, rel=1e-12)  # Gd x 16 -> amplitudes x 4
    assert not np.allclose(road_profiles(iso_road("B", 20.0), band, t, 3, seed=6), a)
    # the synthesis is eq 3.3 on the band's lines: mean square = sum D df over a whole period
    road = iso_road("B", 20.0)
    assert np.mean(a**2, axis=1) == pytest.approx(np.full(3, np.sum(road.psd(band.frequencies)) * band.df), rel=1e-9)
    with pytest.raises(ValueError):
        road_profiles(iso_road(np.array(["A", "B"]), 20.0), band, t, 1, seed=1)
