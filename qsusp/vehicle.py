"""Vehicle parameters of the quarter-car models and the fn/gamma parametrisation."""

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "QuarterCar",
    "spring_stiffness",
    "damping_coefficient",
    "natural_frequency",
    "damping_ratio",
]


@dataclass(frozen=True)
class QuarterCar:
    """Quarter-car masses and tyre properties.

    Parameters
    ----------
    body_mass : float
        Sprung (quarter body) mass mb, kg.
    wheel_mass : float
        Unsprung (wheel assembly) mass mw, kg.
    tyre_stiffness : float
        Tyre vertical stiffness Kt, N/m.
    tyre_damping : float, optional
        Tyre damping Ct, N s/m (used by the appendix model of eq A.1).
    name : str, optional
        Label used in error messages and tables.
    """

    body_mass: float = 250.0
    wheel_mass: float = 50.0
    tyre_stiffness: float = 120000.0
    tyre_damping: float = 0.0
    name: str = "quarter car"

    def __post_init__(self):
        for field in ("body_mass", "wheel_mass", "tyre_stiffness"):
            value = getattr(self, field)
            if not np.isfinite(value) or value <= 0:
                raise ValueError(f"{self.name}: {field} must be positive, got {value!r}")
        if not np.isfinite(self.tyre_damping) or self.tyre_damping < 0:
            raise ValueError(f"{self.name}: tyre_damping must be >= 0, got {self.tyre_damping!r}")

    @property
    def mass_ratio(self) -> float:
        """Wheel-to-body mass ratio mw/mb."""
        return self.wheel_mass / self.body_mass


def spring_stiffness(fn_hz: ArrayLike, body_mass: float) -> NDArray[np.float64]:
    """Suspension stiffness Ks giving the uncoupled body natural frequency fn.

    Parameters
    ----------
    fn_hz : array_like
        fn = sqrt(Ks/mb) / (2 pi), Hz.
    body_mass : float
        mb, kg.

    Returns
    -------
    ndarray
        Ks, N/m.
    """
    return body_mass * (2.0 * np.pi * np.asarray(fn_hz, dtype=float)) ** 2


def damping_coefficient(gamma: ArrayLike, ks: ArrayLike, body_mass: float) -> NDArray[np.float64]:
    """Damping coefficient Cs for a damping ratio gamma = Cs / (2 sqrt(Ks mb)).

    Parameters
    ----------
    gamma : array_like
        Proportion of critical damping of the uncoupled body.
    ks : array_like
        Suspension stiffness, N/m.
    body_mass : float
        mb, kg.

    Returns
    -------
    ndarray
        Cs, N s/m.
    """
    return 2.0 * np.asarray(gamma, dtype=float) * np.sqrt(np.asarray(ks, dtype=float) * body_mass)


def natural_frequency(ks: ArrayLike, body_mass: float) -> NDArray[np.float64]:
    """Uncoupled body natural frequency fn = sqrt(Ks/mb)/(2 pi), Hz.

    Parameters
    ----------
    ks : array_like
        Suspension stiffness Ks, N/m.
    body_mass : float
        mb, kg.

    Returns
    -------
    ndarray
        fn, Hz.
    """
    return np.sqrt(np.asarray(ks, dtype=float) / body_mass) / (2.0 * np.pi)


def damping_ratio(cs: ArrayLike, ks: ArrayLike, body_mass: float) -> NDArray[np.float64]:
    """Damping ratio gamma = Cs / (2 sqrt(Ks mb)) of the uncoupled body.

    Parameters
    ----------
    cs : array_like
        Suspension damping Cs, N s/m.
    ks : array_like
        Suspension stiffness Ks, N/m.
    body_mass : float
        mb, kg.

    Returns
    -------
    ndarray
        gamma (1 is critical damping).
    """
    return np.asarray(cs, dtype=float) / (2.0 * np.sqrt(np.asarray(ks, dtype=float) * body_mass))
