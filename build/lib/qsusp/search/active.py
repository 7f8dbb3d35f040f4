"""Active designs (chapter 5): the full- and limited-state laws that meet a row's SWS and DTL."""

from dataclasses import dataclass

import numpy as np

from ..linear import evaluate
from ..optimal import law_model, quarter_car_law
from .weights import WeightSearch, weights_for_targets


__all__ = ["ActiveDesign", "active_law_metrics", "active_design_for_targets"]


@dataclass(frozen=True)
class ActiveDesign:
    """A chapter-5 active law found by its performance-index weights.

    Attributes
    ----------
    q1, q2 : float
        Weights of the tyre deflection and the working space (R = 1).
    gains : ndarray, shape (4,)
        Printed gains (k1..k4) of :func:`qsusp.models.two_mass`.
    road_relative : bool
    rcp, dtl, sws : float
        Frequency-domain performance (sws in m).
    J : float
        The optimisation's performance index.
    search : WeightSearch
    """

    q1: float
    q2: float
    gains: np.ndarray
    road_relative: bool
    rcp: float
    dtl: float
    sws: float
    J: float
    search: WeightSearch


def active_law_metrics(vehicle, law, road, band, name="active law"):
    """Frequency-domain Metrics of a :class:`qsusp.optimal.QuarterCarLaw` on the two-mass car."""
    return evaluate(law_model(vehicle, law, name=name), road, band)


def active_design_for_targets(vehicle, road, band, sws_target, dtl_target, log_q0, kind="full",
                              form="separate", K0=None, alpha=None, name="active design", rtol=1e-6,
                              q_bounds=(1e4, 1e14), closest=False):
    """The (q1, q2) whose optimal active law has a given SWS and DTL (Tables 5.1, 5.2).

    Parameters
    ----------
    vehicle : QuarterCar
    road : Road
        Evaluation road (the frequency-domain road of chapter 3); its speed is also the speed of the
        optimisation's Hac road ("separate" form).
    band : Band
    sws_target, dtl_target : float
        R.m.s. working space (m) and dynamic tyre load (N).
    log_q0 : array_like, shape (2,)
        Starting log(q1, q2).
    kind : {"full", "limited"}
        Full-state law (section 2.3.1) or limited-state law (section 2.3.2).
    form : str, optional
        Measurement form of the limited-state law (:data:`qsusp.optimal.MEASUREMENT_FORMS`).
    K0 : array_like, optional
        Starting gain of the limited-state optimisation (u = -K g); each trial warm-starts
        from the previous converged gain.
    alpha : float, optional
        Hac's road constant of the "separate" form (required by it).
    name : str, optional
    rtol : float, optional
        Accepted |log(metric / target)|.
    q_bounds : (float, float), optional
        Range of both weights for the least-squares search and the closest point.
    closest : bool, optional
        Return the closest reachable design (``search.met`` False) when no optimal law meets
        both targets, instead of raising.

    Returns
    -------
    ActiveDesign
    """
    start = {"K": None if K0 is None else np.asarray(K0, dtype=float)}

    def law_of(log_q):
        q1, q2 = np.exp(log_q)
        law = quarter_car_law(vehicle, q1, q2, kind, form, start["K"], alpha=alpha, speed=road.speed, name=name)
        if kind == "limited":
            start["K"] = law.K
        return law

    def metrics(log_q):
        m = active_law_metrics(vehicle, law_of(log_q), road, band, name=name)
        return np.array([float(m.sws), float(m.dtl)])

    bounds = (np.log([q_bounds[0]] * 2), np.log([q_bounds[1]] * 2))
    search = weights_for_targets(metrics, [sws_target, dtl_target], log_q0, name, rtol=rtol, bounds=bounds,
                                 closest=closest)
    law = law_of(search.log_weights)
    m = active_law_metrics(vehicle, law, road, band, name=name)
    q1, q2 = search.weights
    return ActiveDesign(float(q1), float(q2), law.gains, law.road_relative, float(m.rcp), float(m.dtl),
                        float(m.sws), float(law.J), search)
