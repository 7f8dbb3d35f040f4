"""Frequency weighting of body acceleration: the thesis's W2 (RCP) and the ISO 2631-1 / BS 6841 weightings.

The thesis weights the squared acceleration by W2(f) (:func:`comfort_weighting`). ISO 2631-1
(1997) and BS 6841 (1987) weight the acceleration amplitude by the modulus of a filter made
of a band limit (second-order Butterworth high pass at f1 and low pass at f2), an
acceleration-velocity transition and an upward step (ISO 8041 parameters):

    Hh = 1 / (1 + sqrt2 w1/s + (w1/s)^2),           Hl = 1 / (1 + sqrt2 s/w2 + (s/w2)^2),
    Ht = (1 + s/w3) / (1 + s/(Q4 w4) + (s/w4)^2),
    Hs = (w5/w6)^2 (1 + s/(Q5 w5) + (s/w5)^2) / (1 + s/(Q6 w6) + (s/w6)^2),     W = K |Hh Hl Ht Hs|.

Wk (ISO 2631-1, vertical, seated): f1 0.4, f2 100, f3 = f4 12.5 Hz, Q4 0.63, f5 2.37 Hz, Q5 0.91,
f6 3.35 Hz, Q6 0.91, K 1. Wb (BS 6841, vertical): f3 = f4 16 Hz, Q4 0.55, f5 2.5 Hz, Q5 0.9,
f6 4 Hz, Q6 0.95, K 1.024.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "comfort_weighting",
    "w2_amplitude",
    "FilterWeighting",
    "WK",
    "WB",
    "wk",
    "wb",
    "weighted_rms",
    "COMFORT_REACTIONS",
    "comfort_reaction",
]


def comfort_weighting(f: ArrayLike) -> NDArray[np.float64]:
    """Weighting W2(f) applied to the body-acceleration PSD (thesis Fig. 3.2).

    The thesis weights *squared* acceleration: f/8 below 4 Hz, 0.5 from 4 to
    8 Hz and 32/f**2 above 8 Hz. The three pieces join continuously.

    Parameters
    ----------
    f : array_like
        Frequency, Hz (positive).

    Returns
    -------
    ndarray
        Dimensionless weight for the acceleration PSD.
    """
    f = np.asarray(f, dtype=float)
    if np.any(f <= 0):
        raise ValueError("comfort_weighting: frequencies must be positive")
    return np.where(f < 4.0, f / 8.0, np.where(f <= 8.0, 0.5, 32.0 / np.maximum(f, 8.0) ** 2))


def w2_amplitude(f: ArrayLike) -> NDArray[np.float64]:
    """The thesis's W2 as an amplitude factor: sqrt of its weight on squared acceleration.

    Parameters
    ----------
    f : array_like
        Frequency, Hz (positive).

    Returns
    -------
    ndarray
        Amplitude factor.
    """
    return np.sqrt(comfort_weighting(f))


@dataclass(frozen=True)
class FilterWeighting:
    """An ISO 8041 whole-body weighting: band limit, a-v transition and upward step (Hz, Q, gain).

    Calling it gives the amplitude factor |W(f)|.

    Parameters
    ----------
    name : str
        Label used in error messages.
    f1, f2 : float
        Band limits (high-pass and low-pass corners), Hz.
    f3, f4 : float
        Acceleration-velocity transition corners, Hz.
    q4 : float
        Quality factor at f4.
    f5, f6 : float
        Upward step corners, Hz.
    q5, q6 : float
        Quality factors at f5 and f6.
    gain : float, optional
        Overall gain (1 for Wk; ISO 8041 gives 1.024 for Wb).
    """

    name: str
    f1: float
    f2: float
    f3: float
    f4: float
    q4: float
    f5: float
    q5: float
    f6: float
    q6: float
    gain: float = 1.0

    def response(self, f: ArrayLike) -> NDArray[np.complex128]:
        """Complex filter response at f (Hz)."""
        f = np.asarray(f, dtype=float)
        if np.any(f <= 0):
            raise ValueError(f"{self.name}: frequencies must be positive")
        s = 2j * np.pi * f
        w1, w2, w3, w4, w5, w6 = (2.0 * np.pi * x for x in (self.f1, self.f2, self.f3, self.f4, self.f5, self.f6))
        high = 1.0 / (1.0 + np.sqrt(2.0) * w1 / s + (w1 / s) ** 2)
        low = 1.0 / (1.0 + np.sqrt(2.0) * s / w2 + (s / w2) ** 2)
        transition = (1.0 + s / w3) / (1.0 + s / (self.q4 * w4) + (s / w4) ** 2)
        step = (w5 / w6) ** 2 * (1.0 + s / (self.q5 * w5) + (s / w5) ** 2) / (1.0 + s / (self.q6 * w6) + (s / w6) ** 2)
        return self.gain * high * low * transition * step

    def __call__(self, f: ArrayLike) -> NDArray[np.float64]:
        return np.abs(self.response(f))


#: ISO 2631-1 Wk, vertical acceleration of a seated person.
WK = FilterWeighting("ISO 2631-1 Wk", 0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91)

#: BS 6841 Wb, vertical acceleration (parameters as ISO 8041 gives them).
WB = FilterWeighting("BS 6841 Wb", 0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024)


def wk(f: ArrayLike) -> NDArray[np.float64]:
    """ISO 2631-1 Wk amplitude factor at f (Hz).

    Parameters
    ----------
    f : array_like
        Frequency, Hz (positive).

    Returns
    -------
    ndarray
        Amplitude factor.
    """
    return WK(f)


def wb(f: ArrayLike) -> NDArray[np.float64]:
    """BS 6841 Wb amplitude factor at f (Hz).

    Parameters
    ----------
    f : array_like
        Frequency, Hz (positive).

    Returns
    -------
    ndarray
        Amplitude factor.
    """
    return WB(f)


def weighted_rms(f: ArrayLike, acceleration_psd: ArrayLike, weighting: Callable[[NDArray[np.float64]], ArrayLike]) -> NDArray[np.float64]:
    """a_w = sqrt(integral |W(f)|^2 S_acc(f) df), trapezoidal over f like every r.m.s. value here.

    Parameters
    ----------
    f : array_like, shape (nf,)
        Hz.
    acceleration_psd : array_like, shape (..., nf)
        One-sided (unweighted) body-acceleration PSD, (m/s^2)^2/Hz.
    weighting : callable
        f -> amplitude factor (:func:`wk`, :func:`wb`, :func:`w2_amplitude`).

    Returns
    -------
    ndarray, shape (...)
        m/s^2.
    """
    f = np.asarray(f, dtype=float)
    return np.sqrt(np.trapezoid(np.asarray(acceleration_psd) * weighting(f) ** 2, f, axis=-1))


#: ISO 2631-1 Annex C: likely reactions to overall weighted r.m.s. acceleration (m/s^2). The annex's ranges
#: overlap; each reaction here starts at the lower end of its range and ends where the next one starts.
COMFORT_REACTIONS = (
    (0.0, "not uncomfortable"),
    (0.315, "a little uncomfortable"),
    (0.5, "fairly uncomfortable"),
    (0.8, "uncomfortable"),
    (1.25, "very uncomfortable"),
    (2.0, "extremely uncomfortable"),
)


def comfort_reaction(aw: ArrayLike) -> "str | NDArray[np.str_]":
    """ISO 2631-1 Annex C words for a_w (m/s^2): 'not uncomfortable' below 0.315 ... 'extremely uncomfortable' above 2.

    Parameters
    ----------
    aw : float or array_like

    Returns
    -------
    str or ndarray of str
    """
    aw = np.asarray(aw, dtype=float)
    if np.any(~np.isfinite(aw)) or np.any(aw < 0):
        raise ValueError(f"comfort_reaction: a_w must be finite and non-negative, got {aw}")
    lower = np.array([b for b, _ in COMFORT_REACTIONS])
    words = np.array([w for _, w in COMFORT_REACTIONS], dtype=object)
    result = words[np.searchsorted(lower, aw, side="right") - 1]
    return str(result) if aw.ndim == 0 else result
