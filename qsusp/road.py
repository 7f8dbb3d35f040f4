"""Road input: displacement spectral densities and synthesised profiles (thesis ch. 1 and 3).

Spectra are one-sided. A spectrum in wavenumber nu (cycles/m) maps to frequency
f (Hz) at speed U by D(f) = D(nu = f/U) / U.
"""

from dataclasses import dataclass

import numpy as np

__all__ = [
    "Road",
    "wavenumber_psd",
    "two_slope_wavenumber_psd",
    "hac_wavenumber_psd",
    "frequency_psd",
    "random_phases",
    "sine_sum_profiles",
    "inverse_fft_profiles",
]


def wavenumber_psd(nu, roughness, exponent):
    """Single-slope displacement PSD D(nu) = B1 nu**-n1 (eq 3.1), m^2/(cycle/m)."""
    nu = np.asarray(nu, dtype=float)
    return roughness * nu ** (-exponent)


def two_slope_wavenumber_psd(nu, roughness, exponent_low, exponent_high, nu_break=1.0 / (2.0 * np.pi)):
    """Dodds and Robson two-slope displacement PSD (eq 1.1).

    ``roughness`` is B1 of the low-wavenumber branch; B2 is chosen so that the
    spectrum is continuous at ``nu_break`` (1/2pi cycles/m in the thesis).

    Parameters
    ----------
    nu : array_like
        Wavenumber, cycles/m.
    roughness : float
        B1, m^2/(cycle/m)^(1-n1).
    exponent_low, exponent_high : float
        n1 below and n2 above the break.
    nu_break : float, optional
        Wavenumber of the slope discontinuity.

    Returns
    -------
    ndarray
    """
    nu = np.asarray(nu, dtype=float)
    b2 = roughness * nu_break ** (exponent_high - exponent_low)
    return np.where(nu < nu_break, roughness * nu ** (-exponent_low), b2 * nu ** (-exponent_high))


def hac_wavenumber_psd(nu, roughness, alpha):
    """Hac's displacement PSD D(nu) = B / (alpha**2 + nu**2), finite at nu = 0 (section 2.3.2)."""
    nu = np.asarray(nu, dtype=float)
    return roughness / (alpha**2 + nu**2)


@dataclass(frozen=True)
class Road:
    """A single-slope road traversed at constant speed (eq 3.2).

    Parameters
    ----------
    roughness : float
        B1, the road roughness constant.
    exponent : float
        n1, the spectral slope (2.5 in the thesis; 2 gives white-noise velocity).
    speed : float
        U, m/s.
    """

    roughness: float
    exponent: float
    speed: float

    def __post_init__(self):
        if not (self.roughness > 0 and self.speed > 0 and np.isfinite(self.exponent)):
            raise ValueError(f"Road: roughness and speed must be positive, got {self}")

    def psd(self, f):
        """Displacement PSD D(f) = B1 U**(n1-1) / f**n1, m^2/Hz (eq 3.2)."""
        return frequency_psd(f, self.roughness, self.exponent, self.speed)


def frequency_psd(f, roughness, exponent, speed):
    """Displacement PSD in frequency, D(f) = B1 U**(n1-1) / f**n1 (eq 3.2).

    Parameters
    ----------
    f : array_like
        Frequency, Hz.
    roughness, exponent, speed : float
        B1, n1 and U.

    Returns
    -------
    ndarray
        m^2/Hz.
    """
    f = np.asarray(f, dtype=float)
    return roughness * speed ** (exponent - 1.0) / f**exponent


def random_phases(n_profiles, n_lines, seed):
    """Independent uniform phase angles in [0, 2 pi) for each profile and spectral line.

    Parameters
    ----------
    n_profiles, n_lines : int
    seed : int
        Seed of numpy's default generator; the same seed gives the same phases.

    Returns
    -------
    ndarray, shape (n_profiles, n_lines)
    """
    rng = np.random.default_rng(seed)
    return rng.uniform(0.0, 2.0 * np.pi, size=(n_profiles, n_lines))


def sine_sum_profiles(t, f, psd, df, phases):
    """Road profiles as sums of sine waves (eq 3.3).

    Y(t) = sum_j sqrt(2 D(f_j) df) sin(2 pi f_j t + psi_j), so the variance of
    each line equals D(f_j) df.

    Parameters
    ----------
    t : array_like, shape (nt,)
        Sample times, s.
    f : array_like, shape (nl,)
        Line frequencies, Hz.
    psd : array_like, shape (nl,)
        One-sided displacement PSD at ``f``, m^2/Hz.
    df : float
        Line spacing, Hz.
    phases : array_like, shape (..., nl)
        Phase angles, rad; leading dimensions give several profiles.

    Returns
    -------
    ndarray, shape (..., nt)
        Displacements, m.
    """
    t = np.asarray(t, dtype=float)
    amplitude = np.sqrt(2.0 * np.asarray(psd, dtype=float) * df)
    angles = 2.0 * np.pi * np.asarray(f)[:, None] * t[None, :]
    phases = np.asarray(phases, dtype=float)
    # sin(a + p) = sin a cos p + cos a sin p keeps this one matrix product per profile set.
    return (amplitude * np.cos(phases)) @ np.sin(angles) + (amplitude * np.sin(phases)) @ np.cos(angles)


def inverse_fft_profiles(n_samples, sample_rate, psd_function, f_min, f_max, phases_seed, n_profiles=1):
    """Road profiles by inverse FFT of amplitudes with random phases (Cebon and Newland).

    Spectral lines are the FFT bins k * sample_rate / n_samples inside
    [f_min, f_max]; each carries amplitude sqrt(2 D(f_k) df) and a random phase,
    so the result equals the sine sum of eq 3.3 on that grid.

    Parameters
    ----------
    n_samples : int
    sample_rate : float
        Hz.
    psd_function : callable
        f -> one-sided displacement PSD, m^2/Hz.
    f_min, f_max : float
        Band of the synthesised lines, Hz.
    phases_seed : int
    n_profiles : int, optional

    Returns
    -------
    t : ndarray, shape (n_samples,)
    profiles : ndarray, shape (n_profiles, n_samples)
    """
    df = sample_rate / n_samples
    bins = np.arange(n_samples // 2 + 1)
    f = bins * df
    inside = (f >= f_min - 1e-12) & (f <= f_max + 1e-12) & (f > 0)
    amplitude = np.zeros_like(f)
    amplitude[inside] = np.sqrt(2.0 * psd_function(f[inside]) * df)
    phases = random_phases(n_profiles, f.size, phases_seed)
    # irfft of (N/2) a e^{i(psi - pi/2)} is sum a sin(2 pi f t + psi), matching eq 3.3.
    spectrum = 0.5 * n_samples * amplitude * np.exp(1j * (phases - 0.5 * np.pi))
    profiles = np.fft.irfft(spectrum, n=n_samples, axis=-1)
    return np.arange(n_samples) / sample_rate, profiles
