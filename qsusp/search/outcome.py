"""The one outcome record of every design search, and the selection of a row's best candidate."""

from dataclasses import dataclass, field

import numpy as np


__all__ = ["DesignOutcome", "OUTCOME_COLUMNS", "weight_family_outcome"]


@dataclass(frozen=True)
class DesignOutcome:
    """The result of a design search, from which the tables are written.

    Attributes
    ----------
    name : str
        The row or system searched for.
    parameters : dict
        Parameter name -> value of the design (NaN when no design was found).
    rcp, dtl, sws : float
        Its performance (sws in m).
    targets_met : bool
    status : str
        ``"met"``, ``"not met"`` (closest design given) or ``"infeasible"`` (no valid design).
    reason : str
        Why the targets are not met (empty when they are).
    evaluations : int
        Designs evaluated (every member of every batch).
    seconds : float
        Wall time of the search.
    on_bound : tuple of str
        Parameters at a bound.
    start : str
        Label of the starting point the design came from.
    details : dict
        Structure-specific extras (e.g. ensemble confidence intervals).
    """

    name: str
    parameters: dict
    rcp: float
    dtl: float
    sws: float
    targets_met: bool
    status: str
    reason: str
    evaluations: int
    seconds: float
    on_bound: tuple = ()
    start: str = ""
    details: dict = field(default_factory=dict)

    def record(self, timing=True):
        """A flat dict for a table row (parameters, metrics in the tables' units, outcome).

        ``timing`` False leaves out ``seconds``, for tables that must be byte-identical from run to run.
        """
        row = {**self.parameters, "rcp": self.rcp, "dtl_n": self.dtl, "sws_cm": 100.0 * self.sws,
               "targets_met": self.targets_met, "status": self.status, "reason": self.reason,
               "on_bound": " ".join(self.on_bound), "start": self.start, "evaluations": self.evaluations,
               "seconds": self.seconds, **self.details}
        if not timing:
            del row["seconds"]
        return row


#: The outcome columns every design table carries, after the design's parameters and metrics (the best-design
#: tables also ``seconds``; the thesis-method tables leave it out so that reruns give byte-identical tables).
OUTCOME_COLUMNS = ["targets_met", "status", "reason", "on_bound", "start", "evaluations"]


def weight_family_outcome(name: str, parameters: dict, rcp: float, dtl: float, sws: float, met: bool, reason: str,
                          evaluations: int, seconds: float, details: dict | None = None,
                          status: str | None = None) -> DesignOutcome:
    """The outcome record of a thesis-method (weight-family) design, as the tables are written from it.

    Parameters
    ----------
    name : str
    parameters : dict
        The design: weights and gains.
    rcp, dtl, sws : float
        Its performance (sws in m; NaN when no design was found).
    met : bool
        Whether it meets the row's targets.
    reason : str
        Why not (empty when met).
    evaluations : int
        Trial laws or simulations of the search.
    seconds : float
    details : dict, optional
        Search-specific extras (the performance index, the misses, ...).
    status : str, optional
        Overrides "met" / "not met" (e.g. "infeasible": no design at all, "outside family").

    Returns
    -------
    DesignOutcome
    """
    return DesignOutcome(name=name, parameters=dict(parameters), rcp=float(rcp), dtl=float(dtl), sws=float(sws),
                         targets_met=bool(met), status=status or ("met" if met else "not met"), reason=reason,
                         evaluations=int(evaluations), seconds=float(seconds), details=dict(details or {}))


class _CountedAsk:
    """Wraps a lockstep search's ``ask`` (:func:`qsusp.search.lockstep.run_lockstep`): counts the designs the search
    asks for, its own share of the evaluations of the batches it took part in."""

    def __init__(self, ask):
        self.ask = ask
        self.evaluations = 0

    def __call__(self, X):
        X = np.atleast_2d(np.asarray(X, dtype=float))
        self.evaluations += X.shape[0]
        return self.ask(X)


class _Counter(_CountedAsk):
    """Wraps a structure: counts the designs it evaluates and returns plain (rcp, dtl, sws) arrays."""

    def __init__(self, structure):
        super().__init__(self._plain)
        self.structure = structure

    def _plain(self, X):
        m = self.structure(X)
        return tuple(np.asarray(a, dtype=float).reshape(X.shape[0]) for a in (m.rcp, m.dtl, m.sws))


def _scales(starts, bounds):
    """Per-parameter scale: the largest start magnitude, floored at 1 % of the bound range."""
    return np.maximum(np.max(np.abs(starts), axis=0), 0.01 * (bounds.upper - bounds.lower))


def _select(problem, bounds, candidates, settings, counter, seconds, dropped, note=""):
    """The outcome from every valid design a search evaluated.

    The least RCP among the designs on the constraints (to ``settings.select_tol``), so that no
    design is "better" only by using the acceptance tolerance; failing that, the least-violating
    design, accepted if it is within the tolerances of the targets.
    """
    targets = problem.targets
    details = {"sws_target_cm": 100.0 * targets.sws, "dtl_target_n": targets.dtl,
               "starts_outside_bounds": " ".join(dropped)}
    if not candidates:
        return DesignOutcome(problem.name, dict.fromkeys(bounds.names, np.nan), np.nan, np.nan, np.nan, False,
                             "infeasible", "no starting design or trial design is stable", counter, seconds,
                             details=details)
    X = np.array([c[0] for c in candidates])
    rcp, dtl, sws = (np.array([c[k] for c in candidates]) for k in (1, 2, 3))
    violation = targets.violation(sws, dtl)
    on_constraints = np.flatnonzero(violation <= settings.select_tol)
    i = on_constraints[np.argmin(rcp[on_constraints])] if on_constraints.size else int(np.argmin(violation))
    met = bool(targets.met(sws[i], dtl[i]))
    reason = "" if met else (
        f"no design within the bounds meets SWS {100 * targets.sws:.4g} cm (+-{100 * targets.sws_rtol:g} %) and DTL "
        f"<= {targets.dtl:.4g} N (+{100 * targets.dtl_rtol:g} %): closest SWS {100 * sws[i]:.4g} cm, DTL "
        f"{dtl[i]:.4g} N{note}")
    return DesignOutcome(problem.name, dict(zip(bounds.names, (float(v) for v in X[i]))), float(rcp[i]),
                         float(dtl[i]), float(sws[i]), met, "met" if met else "not met", reason, counter, seconds,
                         on_bound=bounds.active(X[i], settings.bound_rtol), start=candidates[i][4], details=details)
