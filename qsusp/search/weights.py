"""Weight searches (chapters 5-7): the performance-index weights whose optimal law meets targets."""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..errors import InfeasibleDesignError, QsuspError

if TYPE_CHECKING:
    from collections.abc import Callable
    import numpy.typing as npt


__all__ = ["WeightSearch", "weights_for_targets", "nearest_sweep_point", "sweep_distances"]


@dataclass(frozen=True)
class WeightSearch:
    """Outcome of :func:`weights_for_targets`.

    Attributes
    ----------
    log_weights : ndarray
        Natural logarithms of the weights found.
    values : ndarray
        The metrics at the solution.
    targets : ndarray
    residual : ndarray
        log(values / targets).
    evaluations : int
        Calls of the metric function.
    method : str
        The scipy solver that gave the answer.
    met : bool
        Whether the targets are met (False only for a ``closest=True`` fallback).
    """

    log_weights: np.ndarray
    values: np.ndarray
    targets: np.ndarray
    residual: np.ndarray
    evaluations: int
    method: str
    met: bool = True

    @property
    def weights(self):
        """The weights themselves, exp(log_weights)."""
        return np.exp(self.log_weights)


def weights_for_targets(metrics_of_log_weights: Callable, targets: npt.ArrayLike, log_w0: npt.ArrayLike, name: str, *,
                        rtol: float, diff_step: float, bounds: tuple[npt.ArrayLike, npt.ArrayLike] | None = None,
                        closest: bool = False) -> WeightSearch:
    """Weights (in log space) at which an optimal law's metrics equal their targets.

    Solves log(m_i(log w) / t_i) = 0, i = 1..n, for n log-weights: first Powell's hybrid
    method (``scipy.optimize.root``), then, if that fails, a trust-region least-squares
    search (``scipy.optimize.least_squares``, within ``bounds`` if given) from the same
    start. Working in logarithms keeps every weight positive and the equations well scaled.

    Parameters
    ----------
    metrics_of_log_weights : callable
        log_w (ndarray, shape (n,)) -> metrics (array_like, shape (n,), positive), e.g.
        (SWS, DTL) of the optimal law for log(q1, q2). A :class:`qsusp.errors.QsuspError`
        it raises (unstable or unconverged law) counts as a failed trial point.
    targets : array_like, shape (n,)
        Positive target values, in the metric function's units.
    log_w0 : array_like, shape (n,)
        Starting log-weights.
    name : str
        The row or system searched for, used in the error.
    rtol : float
        Largest accepted |log(m_i / t_i)|.
    diff_step : float
        Relative finite-difference step of the Jacobian (the metrics are only as smooth as
        the inner optimisation's tolerance, so this is well above machine precision).
    bounds : (array_like, array_like), optional
        Lower and upper log-weights for the least-squares search and for the closest point.
    closest : bool, optional
        If True, targets that cannot be met return the least-squares closest point (with
        ``met`` False) instead of raising.

    Returns
    -------
    WeightSearch

    Raises
    ------
    InfeasibleDesignError
        If neither solver meets ``rtol`` (and ``closest`` is False), naming ``name`` and the
        closest point found.
    """
    targets = np.asarray(targets, dtype=float)
    log_w0 = np.asarray(log_w0, dtype=float)
    if targets.shape != log_w0.shape or np.any(targets <= 0):
        raise ValueError(f"{name}: need as many positive targets as weights, got {targets}, {log_w0}")
    calls = {"n": 0, "error": None}
    penalty = np.log(1e3)

    def residual(lw):
        calls["n"] += 1
        if not np.all(np.isfinite(lw)):
            return np.full(targets.shape, penalty)
        try:
            values = np.asarray(metrics_of_log_weights(np.asarray(lw, dtype=float)), dtype=float)
        except QsuspError as exc:
            calls["error"] = exc
            return np.full(targets.shape, penalty)
        if values.shape != targets.shape or not np.all(np.isfinite(values) & (values > 0)):
            return np.full(targets.shape, penalty)
        return np.log(values / targets)

    lo, hi = (np.full(targets.shape, -np.inf), np.full(targets.shape, np.inf)) if bounds is None else \
        (np.asarray(bounds[0], dtype=float), np.asarray(bounds[1], dtype=float))
    start = np.clip(log_w0, lo, hi)
    attempts = (
        ("hybr", lambda: optimize.root(residual, start, method="hybr", options={"xtol": 1e-12, "eps": diff_step})),
        ("least_squares", lambda: optimize.least_squares(residual, start, diff_step=diff_step, bounds=(lo, hi),
                                                         xtol=1e-14, ftol=1e-14, gtol=1e-14)),
    )
    best = None
    for method, solve in attempts:
        x = np.asarray(solve().x, dtype=float)
        r = residual(x)
        if np.max(np.abs(r)) <= rtol:
            return WeightSearch(x, targets * np.exp(r), targets, r, calls["n"], method, True)
        inside = np.all((x >= lo) & (x <= hi))
        if inside and (best is None or np.sum(r**2) < np.sum(best[1] ** 2)):
            best = (x, r, method)
    if closest and best is not None and np.all(np.abs(best[1]) < penalty):
        x, r, method = best
        return WeightSearch(x, targets * np.exp(r), targets, r, calls["n"], method, False)
    detail = f"; last error: {calls['error']}" if calls["error"] is not None else ""
    where = f"best log-weights {np.round(best[0], 4)} leave residuals {np.round(best[1], 5)}" if best else \
        "no trial point inside the bounds"
    raise InfeasibleDesignError(name, f"targets {targets} not met: {where}{detail}")


def nearest_sweep_point(points: npt.ArrayLike, targets: npt.ArrayLike) -> int:
    """Index of the sweep point nearest to the targets, by distance in the logarithms of the metrics.

    The one "nearest start" of the weight searches (chapters 5-7): a sweep maps weights to metrics, and the
    search for a row starts from the weights whose metrics are closest to the row's targets, on a log scale
    because SWS (cm) and DTL (N) differ by orders of magnitude.

    Parameters
    ----------
    points : array_like, shape (n, m)
        Positive metrics of the n sweep points (for example SWS and DTL); NaN rows are never nearest.
    targets : array_like, shape (m,)
        The targets, in the same units.

    Returns
    -------
    int
        Row of ``points``.
    """
    return int(np.nanargmin(sweep_distances(points, targets)))


def sweep_distances(points: npt.ArrayLike, targets: npt.ArrayLike) -> np.ndarray:
    """Squared distances of sweep points from the targets in the logarithms of the metrics (see
    :func:`nearest_sweep_point`); shape (n,).

    Parameters
    ----------
    points : array_like, shape (n, m)
        Positive metrics of the n sweep points (for example SWS and DTL).
    targets : array_like, shape (m,)
        The targets, in the same units.

    Returns
    -------
    ndarray, shape (n,)
        Sum over the metrics of (ln point - ln target)^2 (dimensionless; NaN where a point is NaN).
    """
    return np.sum((np.log(np.asarray(points, dtype=float)) - np.log(np.asarray(targets, dtype=float))) ** 2, axis=1)
