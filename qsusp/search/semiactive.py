"""Semi-active weight searches (chapter 6): the parent active law whose semi-active version meets an SWS
and a DTL."""

from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleDesignError
from ..optimal import quarter_car_full_state, quarter_car_limited_state
from .weights import weights_for_targets


__all__ = ["SemiActiveDesign", "semiactive_design_start", "semiactive_design_for_targets"]


@dataclass(frozen=True)
class SemiActiveDesign:
    """A semi-active law found through the weights of its parent active family.

    Attributes
    ----------
    q1, q2 : float
        Weights of the parent optimal law (tyre deflection, working space; R = 1).
    gains : ndarray, shape (4,)
        Printed gains of the parent law (k1..k4 of :func:`semiactive_law`).
    result : SimulationResult
        The semi-active simulation of the law (batch shape ()).
    search : WeightSearch
        The target search (:func:`weights_for_targets`).
    """

    q1: float
    q2: float
    gains: np.ndarray
    result: object  # qsusp.semiactive.SimulationResult
    search: object


def semiactive_design_start(log_q, sws, dtl, sws_target, dtl_target):
    """Starting log-weights for a target search, interpolated in a sweep of semi-active results.

    The sweep's log(q1, q2) are interpolated linearly over its (log SWS, log DTL) scatter;
    outside the scatter's hull the nearest sweep point (in those logarithms) is used.

    Parameters
    ----------
    log_q : ndarray, shape (n, 2)
    sws, dtl : ndarray, shape (n,)
        Semi-active metrics of the sweep's laws (any units, the same as the targets).
    sws_target, dtl_target : float

    Returns
    -------
    start : ndarray, shape (2,)
    inside : bool
        Whether the targets lie inside the hull of the sweep's (SWS, DTL) points.
    nearest : int
        Index of the sweep point nearest to the targets.
    """
    from scipy.interpolate import LinearNDInterpolator

    points = np.log(np.column_stack([sws, dtl]))
    target = np.log([sws_target, dtl_target])
    nearest = int(np.argmin(np.sum((points - target) ** 2, axis=1)))
    start = LinearNDInterpolator(points, log_q)(target[None, :])[0]
    if np.all(np.isfinite(start)):
        return start, True, nearest
    return np.asarray(log_q, dtype=float)[nearest], False, nearest


def semiactive_design_for_targets(vehicle, family, profiles, sample_rate, sws_target, dtl_target, log_q0, *, speed,
                       form="separate", alpha=None, K0=None, gtol=1e-6, rtol=1e-3, diff_step=1e-3,
                       name="semi-active design",
                       **simulation):
    """The parent active law whose semi-active version has a given r.m.s. SWS and DTL.

    For ``full_state`` the parent family is the full-state Riccati law of weights
    (q1, q2); for the limited-state families it is the limited-state optimum of the
    measurement ``form`` (warm-started from the previous trial). The two log-weights
    are found by :func:`weights_for_targets` on the simulated metrics.

    Parameters
    ----------
    vehicle : QuarterCar
    family : str
        One of :data:`qsusp.semiactive.FAMILIES`.
    profiles : array_like, shape (n_ensembles, nt)
    sample_rate : float
    sws_target, dtl_target : float
        m and N.
    log_q0 : array_like, shape (2,)
        Starting log(q1, q2) (see :func:`semiactive_design_start`).
    speed : float
        U (m/s) of the road the profiles were synthesised for: the speed of the parent
        limited-state laws' Hac road ("separate" form).
    form, alpha : optional
        Limited-state measurement form and Hac's road constant (required by the "separate" form).
    K0 : array_like, optional
        Starting gain of the first limited-state optimisation (u = -K g).
    gtol : float, optional
        Convergence tolerance of each limited-state optimisation.
    rtol, diff_step : float, optional
        Accepted |log(metric / target)| and the relative finite-difference step.
    name : str, optional
    **simulation
        Passed to :func:`qsusp.semiactive.simulate` (lag, time_constant, substeps, transient, band).

    Returns
    -------
    SemiActiveDesign

    Raises
    ------
    InfeasibleDesignError
        If no weights meet the targets within ``rtol``.
    """
    from .. import semiactive as sa  # the compiled simulator, imported only where a semi-active search runs

    if family not in sa.FAMILIES:
        raise ValueError(f"semiactive_design_for_targets: family must be one of {sa.FAMILIES}, got {family!r}")
    warm = {"K": None if K0 is None else np.asarray(K0, dtype=float)}

    def parent(log_q):
        q1, q2 = np.exp(log_q)
        try:
            if family == "full_state":
                return quarter_car_full_state(vehicle, q1, q2, name=name)
            law = quarter_car_limited_state(vehicle, q1, q2, form, warm["K"], alpha=alpha, speed=speed, gtol=gtol,
                                            name=name)
        except (ValueError, np.linalg.LinAlgError) as exc:  # weights so extreme that the matrices break down
            raise InfeasibleDesignError(name, f"no parent law at q1={q1:.4g}, q2={q2:.4g}: {exc}") from exc
        warm["K"] = law.K
        return law

    def run(gains):
        return sa.simulate(vehicle, sa.semiactive_law(gains, family, name=name), profiles, sample_rate, **simulation)

    def metrics(log_q):
        m = run(parent(log_q).gains).metrics
        return np.array([float(m.sws), float(m.dtl)])

    search = weights_for_targets(metrics, [sws_target, dtl_target], log_q0, name, rtol=rtol, diff_step=diff_step)
    law = parent(search.log_weights)
    q1, q2 = search.weights
    return SemiActiveDesign(float(q1), float(q2), law.gains, run(law.gains), search)
