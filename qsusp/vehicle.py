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
        Tyre damping Ct, N s/m (used by the appendix model of eq A.1); 0, the default, is a tyre without a
        damper (the model of chapters 4-7), not a value of one.
    name : str, optional
        Label used in error messages and tables.

    There is no default car: the thesis's (250 kg, 50 kg, 120 kN/m) is the config's ``vehicle``.
    """

    body_mass: float
    wheel_mass: float
    tyre_stiffness: float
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

    def with_mass_ratio(self, mass_ratio, name=None):
        """The same body and tyre with the wheel mass ``mass_ratio`` x the body mass.

        Parameters
        ----------
        mass_ratio : float
            mw/mb.
        name : str, optional
            Label of the new car (default ``"mw/mb=<ratio>"``).

        Returns
        -------
        QuarterCar
        """
        return QuarterCar(self.body_mass, mass_ratio * self.body_mass, self.tyre_stiffness, self.tyre_damping,
                          name=f"mw/mb={mass_ratio:g}" if name is None else name)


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
