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

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import logging

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray
from scipy import optimize

from .linear import Band, evaluate
from .models import two_mass
from .road import Road
from .vehicle import QuarterCar, damping_ratio, natural_frequency

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping, Sequence
    import numpy.typing as npt

_log = logging.getLogger("qsusp.identification")

__all__ = [
    "AppendixIdentification",
    "identify_appendix_vehicle",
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


def identify(residual: Callable, x0: Sequence[float], names: Sequence[str], lower: Sequence[float] | None = None,
             upper: Sequence[float] | None = None, xtol: float = 1e-12) -> Identification:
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


def identify_candidates(residuals: Mapping, x0: Sequence[float], names: Sequence[str],
                        lower: Sequence[float] | None = None, upper: Sequence[float] | None = None) -> tuple:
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


def rounding_sigma(value: npt.ArrayLike, decimals: npt.ArrayLike, floor: float = 0.0) -> np.ndarray:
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


def passive_residuals(vehicle: QuarterCar, observations: PassiveObservations, band: Band | npt.ArrayLike) -> np.ndarray:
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


def hint_residuals(body_mass: float, hints: Sequence[Hint]) -> np.ndarray:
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


def vehicle_residual(observations: PassiveObservations, band: Band | npt.ArrayLike, hints: Sequence[Hint] = (),
                     name: str = "identified vehicle") -> Callable:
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


@dataclass(frozen=True)
class AppendixIdentification:
    """The appendix vehicle identified from Table A.1 (:func:`identify_appendix_vehicle`).

    Attributes
    ----------
    candidates : DataFrame
        One row per candidate band: the fit, its cost and its misfits (%); ``selected`` marks the least cost.
    residuals : DataFrame
        Per Table A.1 row, the identified vehicle's RCP, DTL, SWS beside the printed ones, and the configured
        vehicle's misfits (%).
    record : dict
        The identified vehicle, its standard errors, band, cost and hint residuals.
    """

    candidates: object
    residuals: object
    record: dict


def identify_appendix_vehicle(p: Mapping, thesis: pd.DataFrame) -> AppendixIdentification:
    """Identify the appendix's lost vehicle (mb, mw, Kt, Ct) from Table A.1 and the text's hints.

    Every row of Table A.1 is a (Ks, Cs) design that needs the working-space limit under its road condition and
    has the printed RCP and DTL. The fit minimises, over log(mb, mw, Kt, Ct), the squared log-ratios of the
    model's RCP, DTL and SWS to the printed values, each divided by the printed value's rounding (half a unit of
    the last digit; for the SWS, the rounding of the printed Cs) combined with a model floor, plus the fn/gamma
    hints of the text, for each candidate analysis band; the band of least cost is the one the appendix used.

    Parameters
    ----------
    p : mapping
        The config's ``adjustable``: ``conditions``, ``exponent``, ``sws_limit_cm``, ``vehicle``, ``band`` and
        ``identification`` (``model_floor``, ``hints``, ``candidate_bands``, ``start``, ``lower``, ``upper``).
    thesis : DataFrame
        Table A.1 as published.

    Returns
    -------
    AppendixIdentification
    """
    fit = p["identification"]
    roads = tuple(Road(p["conditions"][g]["roughness"], p["exponent"], p["conditions"][g]["speed"]) for g in thesis["group"])
    sws_target = p["sws_limit_cm"] / 100.0
    floor = fit["model_floor"]
    observed = np.stack([thesis["rcp"], thesis["dtl_n"], np.full(len(thesis), sws_target)], axis=-1)
    sigma = np.stack([rounding_sigma(thesis["rcp"], 4, floor), rounding_sigma(thesis["dtl_n"], 0, floor),
                      rounding_sigma(thesis["cs"], 0, floor)], axis=-1)
    observations = PassiveObservations(thesis["ks"].to_numpy(), thesis["cs"].to_numpy(), roads, observed, sigma)
    hints = [Hint(**h) for h in fit["hints"]]
    bands = {tuple(b): Band(*b) for b in fit["candidate_bands"]}
    residuals = {key: vehicle_residual(observations, band, hints) for key, band in bands.items()}
    fits, best = identify_candidates(residuals, fit["start"], VEHICLE_PARAMETERS, lower=fit["lower"],
                                     upper=fit["upper"])

    rows = []
    for key, result in fits.items():
        rel = np.log(passive_metrics(quarter_car(result.values), observations, bands[key]) / observed)
        rows.append({"f_min": key[0], "f_max": key[1], "df": key[2], **result.as_dict(), "cost": result.cost,
                     "cost_per_dof": result.cost / result.dof, "rcp_rms_pct": 100 * np.sqrt(np.mean(rel[:, 0] ** 2)),
                     "dtl_rms_pct": 100 * np.sqrt(np.mean(rel[:, 1] ** 2)), "sws_rms_pct": 100 * np.sqrt(np.mean(rel[:, 2] ** 2)),
                     "worst_pct": 100 * np.max(np.abs(rel)), "selected": key == best})
        _log.info("band %s: %s cost %.4g", key, result.as_dict(), result.cost)
    candidates = pd.DataFrame(rows)

    result = fits[best]
    vehicle = quarter_car(result.values)
    model = passive_metrics(vehicle, observations, bands[best])
    configured = quarter_car([p["vehicle"][n] for n in VEHICLE_PARAMETERS])
    at_config = passive_metrics(configured, observations, Band(**p["band"]))
    residual_table = pd.DataFrame({
        "group": thesis["group"], "no": thesis["no"], "ks": thesis["ks"], "cs": thesis["cs"],
        "rcp": model[:, 0], "rcp_thesis": thesis["rcp"], "dtl_n": model[:, 1], "dtl_n_thesis": thesis["dtl_n"],
        "sws_cm": 100 * model[:, 2], "sws_cm_thesis": 100 * sws_target,
        "rcp_config_pct": 100 * (at_config[:, 0] / thesis["rcp"] - 1), "dtl_config_pct": 100 * (at_config[:, 1] / thesis["dtl_n"] - 1),
        "sws_config_pct": 100 * (at_config[:, 2] / sws_target - 1),
    })
    n_hint = 2 * len(hints)
    record = {
        "method": "weighted least squares on log(mb, mw, Kt, Ct) (scipy least_squares, trust-region reflective)",
        "parameters": VEHICLE_PARAMETERS,
        "values": result.as_dict(),
        "std_errors": dict(zip(VEHICLE_PARAMETERS, result.std_errors)),
        "configured": {n: p["vehicle"][n] for n in VEHICLE_PARAMETERS},
        "band": dict(zip(("f_min", "f_max", "df"), best)),
        "configured_band": p["band"],
        "cost": result.cost, "dof": result.dof, "cost_per_dof": result.cost / result.dof,
        "n_table_residuals": int(result.residuals.size - n_hint), "n_hint_residuals": n_hint,
        "hint_residuals": result.residuals[-n_hint:] if n_hint else [],
        "worst_table_pct": float(100 * np.max(np.abs(np.log(model / observed)))),
        "worst_config_pct": float(100 * np.max(np.abs(np.log(at_config / observed)))),
        "fn_of_hints": {str(h.ks): float(np.sqrt(h.ks / result.values[0]) / (2 * np.pi)) for h in hints},
        "success": result.success, "nfev": result.nfev,
    }
    _log.info("selected band %s: %s", best, result.as_dict())
    return AppendixIdentification(candidates, residual_table, record)
