"""Least-squares identification of quarter-car parameters from published results.

The appendix of the thesis studies a production car whose base parameters were printed
only in the lost Fig A.1. What survives are Table A.1 (for 18 (Ks, Cs) designs under three
road conditions: RCP, DTL and the working space of 4 cm they were chosen for) and a few
hints in the text (fn and gamma of named designs). This module recovers the vehicle
(mb, mw, Kt, Ct) by weighted least squares on those numbers.

The machinery is generic: :func:`identify` fits any residual function of positive
parameters (searching their logarithms with scipy's ``least_squares``) and returns the
estimate with its standard errors; :func:`identify_candidates` repeats a fit for several
alternative modelling choices (for example, analysis bands) and ranks them by their cost.
:func:`passive_residuals` and :func:`hint_residuals` are the residuals of published passive
results and of published fn/gamma hints.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from .linear import Band, evaluate
from .models import two_mass
from .vehicle import QuarterCar, damping_ratio, natural_frequency

__all__ = [
    "Identification",
    "identify",
    "identify_candidates",
    "rounding_sigma",
    "PassiveObservations",
    "passive_metrics",
    "passive_residuals",
    "Hint",
    "hint_residuals",
    "quarter_car",
    "vehicle_residual",
    "VEHICLE_PARAMETERS",
]

#: Names (and order) of the identified vehicle parameters.
VEHICLE_PARAMETERS = ("body_mass", "wheel_mass", "tyre_stiffness", "tyre_damping")


@dataclass(frozen=True)
class Identification:
    """Result of a least-squares identification.

    Attributes
    ----------
    names : tuple of str
        Parameter names.
    values : ndarray
        Estimates.
    std_errors : ndarray
        Standard errors from the Jacobian at the solution, scaled by the residual
        variance (cost / degrees of freedom), in the parameters' units.
    residuals : ndarray
        Weighted residuals at the solution (dimensionless).
    cost : float
        Sum of squared weighted residuals.
    success : bool
        scipy's convergence flag.
    nfev : int
        Residual evaluations.
    message : str
        scipy's termination message.
    """

    names: tuple
    values: np.ndarray
    std_errors: np.ndarray
    residuals: np.ndarray
    cost: float
    success: bool
    nfev: int
    message: str

    @property
    def dof(self):
        """Degrees of freedom: residuals minus parameters."""
        return self.residuals.size - len(self.names)

    @property
    def rms_residual(self):
        """Root-mean-square weighted residual."""
        return float(np.sqrt(np.mean(self.residuals**2)))

    def as_dict(self):
        """Parameter name -> estimate."""
        return {n: float(v) for n, v in zip(self.names, self.values)}


def identify(residual, x0, names, lower=None, upper=None, xtol=1e-12):
    """Weighted least-squares estimate of positive parameters.

    The search runs over the logarithms of the parameters, so every trial is positive
    and the parameters' very different scales (kg, N/m) do not matter.

    Parameters
    ----------
    residual : callable
        ``residual(values) -> ndarray`` of weighted residuals (each a deviation divided by
        its uncertainty), for a 1-D array of parameter values.
    x0 : sequence of float
        Positive starting values.
    names : sequence of str
        Parameter names, same length as ``x0``.
    lower, upper : sequence of float, optional
        Positive bounds on the parameters.
    xtol : float, optional
        Tolerance on the log-parameters.

    Returns
    -------
    Identification

    Raises
    ------
    ValueError
        If a starting value or bound is not positive, or the sizes disagree.
    """
    x0 = np.asarray(x0, dtype=float)
    names = tuple(names)
    if x0.ndim != 1 or x0.size != len(names):
        raise ValueError(f"identify: {len(names)} names for {x0.size} starting values")
    if np.any(x0 <= 0):
        raise ValueError("identify: starting values must be positive (the search is over their logarithms)")
    lo = np.full(x0.size, -np.inf) if lower is None else np.log(np.asarray(lower, dtype=float))
    hi = np.full(x0.size, np.inf) if upper is None else np.log(np.asarray(upper, dtype=float))
    start = np.clip(np.log(x0), lo + 1e-12, hi - 1e-12)
    result = optimize.least_squares(lambda p: np.asarray(residual(np.exp(p)), dtype=float), start,
                                    bounds=(lo, hi), xtol=xtol, ftol=1e-14, gtol=1e-14)
    values = np.exp(result.x)
    cost = float(np.sum(result.fun**2))
    dof = max(result.fun.size - x0.size, 1)
    jac = result.jac
    try:
        cov_log = np.linalg.inv(jac.T @ jac) * cost / dof
        std = values * np.sqrt(np.clip(np.diag(cov_log), 0.0, None))
    except np.linalg.LinAlgError:
        std = np.full(x0.size, np.nan)
    return Identification(names, values, std, np.asarray(result.fun), cost, bool(result.success),
                          int(result.nfev), str(result.message))


def identify_candidates(residuals, x0, names, lower=None, upper=None):
    """Fit the same parameters under several alternative modelling choices.

    Parameters
    ----------
    residuals : mapping
        Label -> residual function (as for :func:`identify`).
    x0, names, lower, upper
        As for :func:`identify`.

    Returns
    -------
    fits : dict
        Label -> Identification, in the mapping's order.
    best : label
        The label of least cost.
    """
    fits = {label: identify(r, x0, names, lower, upper) for label, r in residuals.items()}
    best = min(fits, key=lambda label: fits[label].cost)
    return fits, best


def rounding_sigma(value, decimals, floor=0.0):
    """Relative uncertainty of a printed value: half a unit of its last digit, with a floor.

    Parameters
    ----------
    value : array_like
        Printed values.
    decimals : array_like
        Number of printed decimals (negative for rounding to tens, ...).
    floor : float, optional
        Relative model/numerical uncertainty added in quadrature.

    Returns
    -------
    ndarray
        sqrt((0.5 * 10**-decimals / |value|)**2 + floor**2).
    """
    value = np.abs(np.asarray(value, dtype=float))
    half_unit = 0.5 * 10.0 ** (-np.asarray(decimals, dtype=float))
    return np.sqrt((half_unit / value) ** 2 + floor**2)


def quarter_car(values: ArrayLike, name: str = "identified vehicle") -> QuarterCar:
    """The QuarterCar of (mb, mw, Kt, Ct) in the order of :data:`VEHICLE_PARAMETERS`.

    Parameters
    ----------
    values : array_like, shape (4,)
        mb (kg), mw (kg), Kt (N/m), Ct (N s/m).
    name : str, optional

    Returns
    -------
    QuarterCar
    """
    mb, mw, kt, ct = (float(v) for v in values)
    return QuarterCar(body_mass=mb, wheel_mass=mw, tyre_stiffness=kt, tyre_damping=ct, name=name)


@dataclass(frozen=True)
class PassiveObservations:
    """Published results of passive two-mass designs.

    Attributes
    ----------
    ks, cs : ndarray, shape (n,)
        Suspension stiffness (N/m) and damping (N s/m) of each design.
    roads : tuple of Road, length n
        The road (roughness, speed) each design was evaluated on.
    observed : ndarray, shape (n, 3)
        Published RCP, DTL (N) and SWS (m); NaN where not published.
    sigma : ndarray, shape (n, 3)
        Relative uncertainty of each published value (see :func:`rounding_sigma`).
    """

    ks: np.ndarray
    cs: np.ndarray
    roads: tuple
    observed: np.ndarray
    sigma: np.ndarray

    def __post_init__(self):
        n = np.asarray(self.ks).size
        if not (np.asarray(self.cs).size == n == len(self.roads)
                and np.shape(self.observed) == np.shape(self.sigma) == (n, 3)):
            raise ValueError("PassiveObservations: ks, cs, roads, observed and sigma disagree in size")


def passive_metrics(vehicle: QuarterCar, observations: "PassiveObservations", band: Band) -> NDArray[np.float64]:
    """RCP, DTL and SWS of the observed designs for a vehicle, shape (n, 3).

    Designs on the same road are evaluated in one batch.

    Parameters
    ----------
    vehicle : QuarterCar
    observations : PassiveObservations
        The designs and the roads they were published on.
    band : Band

    Returns
    -------
    ndarray, shape (n, 3)
    """
    ks, cs = np.asarray(observations.ks, dtype=float), np.asarray(observations.cs, dtype=float)
    out = np.empty((ks.size, 3))
    for road in dict.fromkeys(observations.roads):
        rows = np.array([r == road for r in observations.roads])
        m = evaluate(two_mass(vehicle, ks[rows], cs[rows], name=f"{vehicle.name} on {road}"), road, band)
        out[rows] = np.stack([m.rcp, m.dtl, m.sws], axis=-1)
    return out


def passive_residuals(vehicle, observations, band):
    """Weighted log-ratio residuals of the published passive results.

    Parameters
    ----------
    vehicle : QuarterCar
    observations : PassiveObservations
    band : Band or array_like

    Returns
    -------
    ndarray
        log(model / published) / sigma for every published (finite) value, row-major.
    """
    model = passive_metrics(vehicle, observations, band)
    known = np.isfinite(observations.observed)
    return np.log(model[known] / observations.observed[known]) / observations.sigma[known]


@dataclass(frozen=True)
class Hint:
    """A design named in the text with its printed fn and damping ratio.

    Attributes
    ----------
    ks, cs : float
        Stiffness (N/m) and damping (N s/m) of the design.
    fn_hz, gamma : float
        Printed uncoupled natural frequency and damping ratio.
    fn_tol, gamma_tol : float
        Their absolute uncertainties (half a unit of the last printed digit).
    """

    ks: float
    cs: float
    fn_hz: float
    gamma: float
    fn_tol: float
    gamma_tol: float


def hint_residuals(body_mass, hints):
    """Residuals (model - printed) / tolerance of fn and gamma for each hint.

    Parameters
    ----------
    body_mass : float
        mb, kg.
    hints : sequence of Hint

    Returns
    -------
    ndarray, shape (2 * len(hints),)
    """
    out = []
    for h in hints:
        out.append((natural_frequency(h.ks, body_mass) - h.fn_hz) / h.fn_tol)
        out.append((damping_ratio(h.cs, h.ks, body_mass) - h.gamma) / h.gamma_tol)
    return np.asarray(out, dtype=float)


def vehicle_residual(observations, band, hints=(), name="identified vehicle"):
    """Residual function of (mb, mw, Kt, Ct) for published passive results and hints.

    Parameters
    ----------
    observations : PassiveObservations
    band : Band or array_like
        Analysis band the published results are assumed to come from.
    hints : sequence of Hint, optional
        Printed fn/gamma of named designs (they constrain mb only).
    name : str, optional

    Returns
    -------
    callable
        values -> concatenated residuals, for :func:`identify` with names
        :data:`VEHICLE_PARAMETERS`.
    """
    def residual(values):
        table = passive_residuals(quarter_car(values, name), observations, band)
        return np.concatenate([table, hint_residuals(values[0], hints)])

    return residual
