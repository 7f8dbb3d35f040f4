"""Frequency weighting of body acceleration for the ride comfort parameter (RCP)."""

import numpy as np

__all__ = ["comfort_weighting"]


def comfort_weighting(f):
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
