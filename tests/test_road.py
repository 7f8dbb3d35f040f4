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
