"""Road input: displacement spectral densities and synthesised profiles (thesis ch. 1 and 3).

Spectra are one-sided. A spectrum in wavenumber nu (cycles/m) maps to frequency
f (Hz) at speed U by D(f) = D(nu = f/U) / U.

ISO 8608 writes the same single-slope spectrum as Gd(n) = Gd(n0) (n / n0)**-w with
n0 = 0.1 cycles/m and waviness w (2 for its classes A-H), so a class is the thesis's
road with B1 = Gd(n0) n0**w and n1 = w (:func:`iso_road`), and the thesis's road
(B1 = 3.14e-6, n1 = 2.5) has Gd(n0) = B1 n0**-2.5 (:func:`gd_n0`).
"""

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from .linear import Band

__all__ = [
    "Road",
    "wavenumber_psd",
    "two_slope_wavenumber_psd",
    "hac_wavenumber_psd",
    "frequency_psd",
    "random_phases",
    "sine_sum_profiles",
    "inverse_fft_profiles",
    "ISO_N0",
    "ISO_WAVINESS",
    "ISO_CLASSES",
    "iso_gd_n0",
    "iso_class_bounds",
    "iso_class_of",
    "iso_roughness",
    "gd_n0",
    "iso_road",
    "road_profiles",
]

#: ISO 8608 reference wavenumber n0, cycles/m.
ISO_N0 = 0.1

#: ISO 8608 waviness of its classes (white road velocity).
ISO_WAVINESS = 2.0

#: ISO 8608 road classes, smoothest first; class k (0-based) has Gd(n0) = 16e-6 * 4**k m^3.
ISO_CLASSES = ("A", "B", "C", "D", "E", "F", "G", "H")


def wavenumber_psd(nu: ArrayLike, roughness: ArrayLike, exponent: ArrayLike) -> NDArray[np.float64]:
    """Single-slope displacement PSD D(nu) = B1 nu**-n1 (eq 3.1), m^2/(cycle/m).

    Parameters
    ----------
    nu : array_like
        Wavenumber, cycles/m.
    roughness : array_like
        B1, m^2/(cycle/m)^(1-n1).
    exponent : array_like
        n1.

    Returns
    -------
    ndarray
    """
    nu = np.asarray(nu, dtype=float)
    return roughness * nu ** (-exponent)


def two_slope_wavenumber_psd(nu: ArrayLike, roughness: float, exponent_low: float, exponent_high: float,
                             nu_break: float = 1.0 / (2.0 * np.pi)) -> NDArray[np.float64]:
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


def hac_wavenumber_psd(nu: ArrayLike, roughness: ArrayLike, alpha: ArrayLike) -> NDArray[np.float64]:
    """Hac's displacement PSD D(nu) = B / (alpha**2 + nu**2), finite at nu = 0 (section 2.3.2).

    Parameters
    ----------
    nu : array_like
        Wavenumber, cycles/m.
    roughness : array_like
        B, m^2 cycle/m.
    alpha : array_like
        Hac's road constant, cycles/m.

    Returns
    -------
    ndarray
    """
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

    The three may be arrays that broadcast together (a batch of roads): ``psd(f)``
    then has the batch shape followed by the frequency axis, which the evaluator
    broadcasts against a design batch.
    """

    roughness: float
    exponent: float
    speed: float

    def __post_init__(self):
        values = np.asarray(self.roughness), np.asarray(self.speed), np.asarray(self.exponent)
        if not (np.all(values[0] > 0) and np.all(values[1] > 0) and np.all(np.isfinite(values[2]))):
            raise ValueError(f"Road: roughness and speed must be positive, got {self}")

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """Broadcast shape of a batch of roads (() for one road)."""
        return np.broadcast_shapes(*(np.shape(v) for v in (self.roughness, self.exponent, self.speed)))

    def psd(self, f: ArrayLike) -> NDArray[np.float64]:
        """Displacement PSD D(f) = B1 U**(n1-1) / f**n1, m^2/Hz (eq 3.2), shape batch + f.shape."""
        f = np.asarray(f, dtype=float)
        expand = (lambda v: np.asarray(v, dtype=float)[(...,) + (None,) * f.ndim]) if self.batch_shape else np.asarray
        return frequency_psd(f, expand(self.roughness), expand(self.exponent), expand(self.speed))


def frequency_psd(f: ArrayLike, roughness: ArrayLike, exponent: ArrayLike, speed: ArrayLike) -> NDArray[np.float64]:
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


def random_phases(n_profiles: int, n_lines: int, seed: int) -> NDArray[np.float64]:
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


def sine_sum_profiles(t: ArrayLike, f: ArrayLike, psd: ArrayLike, df: float, phases: ArrayLike) -> NDArray[np.float64]:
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


def inverse_fft_profiles(n_samples: int, sample_rate: float, psd_function: Callable[[NDArray[np.float64]], ArrayLike], f_min: float,
                         f_max: float, phases_seed: int, n_profiles: int = 1) -> NDArray[np.float64]:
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


def iso_gd_n0(road_class: str) -> float:
    """Geometric-mean Gd(n0) of an ISO 8608 class, m^3 (16e-6 for A, times 4 per class).

    Parameters
    ----------
    road_class : str or sequence of str
        ``"A"`` .. ``"H"``.

    Returns
    -------
    float or ndarray
    """
    classes = np.atleast_1d(road_class)
    unknown = [c for c in classes if c not in ISO_CLASSES]
    if unknown:
        raise ValueError(f"iso_gd_n0: unknown ISO 8608 class {unknown[0]!r} (one of {', '.join(ISO_CLASSES)})")
    values = 16e-6 * 4.0 ** np.array([ISO_CLASSES.index(c) for c in classes], dtype=float)
    return float(values[0]) if np.ndim(road_class) == 0 else values


def iso_class_bounds(road_class: str) -> tuple[float, float]:
    """Lower and upper Gd(n0) of an ISO 8608 class (a factor 2 either side of its mean), m^3.

    Parameters
    ----------
    road_class : str
        "A" to "H".

    Returns
    -------
    tuple of float
    """
    mean = iso_gd_n0(road_class)
    return mean / 2.0, mean * 2.0


def iso_class_of(gd: float) -> str:
    """The ISO 8608 class whose bounds hold Gd(n0) (lower bound inclusive).

    Parameters
    ----------
    gd : float
        Gd(n0), m^3.

    Returns
    -------
    str
        ``"A"`` .. ``"H"``.

    Raises
    ------
    ValueError
        Outside class A's lower bound or class H's upper bound.
    """
    index = int(np.floor(np.log(gd / (16e-6 / 2.0)) / np.log(4.0))) if gd > 0 else -1
    if not 0 <= index < len(ISO_CLASSES):
        raise ValueError(f"iso_class_of: Gd(n0) = {gd:.4g} m^3 lies outside ISO 8608 classes A-H")
    return ISO_CLASSES[index]


def iso_roughness(gd: ArrayLike, waviness: float = ISO_WAVINESS, n0: float = ISO_N0) -> float | NDArray[np.float64]:
    """The thesis's B1 of an ISO spectrum: Gd(n0) (n / n0)**-w = B1 n**-w gives B1 = Gd(n0) n0**w.

    Parameters
    ----------
    gd : array_like
        Gd(n0), m^3.
    waviness : float, optional
        w (ISO 8608's classes: 2).
    n0 : float, optional
        Reference wavenumber, cycles/m (ISO 8608: 0.1).

    Returns
    -------
    float or ndarray
        B1 (a float for a scalar ``gd``).
    """
    return np.asarray(gd, dtype=float) * n0**waviness if np.ndim(gd) else float(gd) * n0**waviness


def gd_n0(road: Road, n0: float = ISO_N0) -> float | NDArray[np.float64]:
    """ISO form of a single-slope road: Gd(n0) = B1 n0**-n1, m^3 (the thesis's road: 9.93e-4).

    Parameters
    ----------
    road : Road
        One road or a batch.
    n0 : float, optional
        Reference wavenumber, cycles/m (ISO 8608: 0.1).

    Returns
    -------
    float or ndarray
        Gd(n0) (a float for one road).
    """
    value = np.asarray(road.roughness, dtype=float) * n0 ** (-np.asarray(road.exponent, dtype=float))
    return value if road.batch_shape else float(value)


def iso_road(road_class: "str | Sequence[str] | None", speed: ArrayLike, waviness: float = ISO_WAVINESS, gd: ArrayLike | None = None) -> Road:
    """An ISO 8608 road at a speed, as a :class:`Road` the evaluator takes like the thesis's.

    Parameters
    ----------
    road_class : str or sequence of str
        ``"A"`` .. ``"H"`` (the class's geometric mean Gd(n0)); ignored if ``gd`` is given.
    speed : float or array_like
        m/s; classes and speeds broadcast (for a class x speed batch pass
        ``np.array(classes)[:, None]`` and a speed row).
    waviness : float, optional
        w, 2 for ISO 8608 (white road velocity); any positive value.
    gd : float or array_like, optional
        Gd(n0) in m^3 instead of a class's mean.

    Returns
    -------
    Road
        Roughness Gd(n0) n0**w and exponent w.
    """
    if gd is None:
        classes = np.asarray(road_class)
        gd = iso_gd_n0(classes.ravel().tolist()).reshape(classes.shape) if classes.ndim else iso_gd_n0(str(classes))
    roughness, speed = np.broadcast_arrays(iso_roughness(gd, waviness), np.asarray(speed, dtype=float))
    if roughness.ndim == 0:
        return Road(float(roughness), float(waviness), float(speed))
    return Road(roughness, waviness, speed)


def road_profiles(road: Road, band: "Band", t: ArrayLike, n_profiles: int, seed: int) -> NDArray[np.float64]:
    """Seeded road profiles of a road on a band's lines by the sine sum of eq 3.3.

    Parameters
    ----------
    road : Road
        One road (no batch).
    band : Band
        Lines and spacing of the synthesis (the analysis band).
    t : array_like, shape (nt,)
        Sample times, s.
    n_profiles : int
    seed : int
        Seed of the phases (:func:`random_phases`): the same seed gives the same phases
        for every road, so profiles of two roads of one slope differ by a factor only.

    Returns
    -------
    ndarray, shape (n_profiles, nt)
    """
    if road.batch_shape:
        raise ValueError(f"road_profiles: one road at a time, got a batch of shape {road.batch_shape}")
    f = band.frequencies
    return sine_sum_profiles(t, f, road.psd(f), band.df, random_phases(n_profiles, f.size, seed))


def gaussian_profiles(road, band, sample_rate, period, n_samples, n_profiles, seed):
    """Gaussian road profiles: random-amplitude, random-phase lines on a 1/period grid over a band.

    Each line f_k = k / T (T = period / sample_rate) inside [band.f_min, band.f_max] carries
    a_k cos(2 pi f_k t) + b_k sin(2 pi f_k t) with a_k, b_k independent N(0, D(f_k) / T),
    so every sample is Gaussian with the band's variance (unlike the fixed-amplitude sine
    sum of eq 3.3, whose tails are lighter), and profiles of different seeds are independent
    realisations. The profile repeats with ``period`` samples (the simulator then
    interpolates it exactly, :func:`qsusp.semiactive.refine_road`).

    Parameters
    ----------
    road : Road
        One road (no batch).
    band : Band
        Only its limits are used; the lines are on the 1/T grid.
    sample_rate : float
        Hz.
    period : int
        Samples per period (even).
    n_samples : int
        Samples returned per profile (the period repeated as needed).
    n_profiles : int
    seed : int

    Returns
    -------
    ndarray, shape (n_profiles, n_samples)
    """
    if road.batch_shape:
        raise ValueError(f"gaussian_profiles: one road at a time, got a batch of shape {road.batch_shape}")
    duration = period / sample_rate
    k = np.arange(int(np.ceil(band.f_min * duration - 1e-9)), int(np.floor(band.f_max * duration + 1e-9)) + 1)
    k = k[(k > 0) & (k < period // 2)]
    f = k / duration
    rng = np.random.default_rng(seed)
    a, b = rng.standard_normal((2, n_profiles, k.size)) * np.sqrt(road.psd(f) / duration)
    spectrum = np.zeros((n_profiles, period // 2 + 1), dtype=complex)
    spectrum[:, k] = 0.5 * period * (a - 1j * b)  # irfft of (N/2)(a - i b) at bin k is a cos + b sin
    one_period = np.fft.irfft(spectrum, n=period, axis=-1)
    return one_period[:, np.arange(n_samples) % period]
