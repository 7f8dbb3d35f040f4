"""The best-design front end: the methods by name, the least-RCP design of a structure per row, DTL floors."""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import replace

import numpy as np

from ..linear import Metrics
from .problems import DesignProblem, Targets
from .slsqp import SLSQPSettings, slsqp_designs, slsqp_search
from .surrogate import SurrogateSettings, surrogate_designs

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    from .outcome import DesignOutcome
    from .problems import Bounds


__all__ = ["settings_from_config", "METHODS", "SEARCHES", "best_designs", "best_design_search", "dtl_floors", "dtl_floor_bound", "dominates",
           "dominance_reasons"]


def settings_from_config(section: dict) -> tuple:
    """The method name and its settings from a config block ``{method: ..., <settings>}``.

    Parameters
    ----------
    section : dict
        ``method`` (a key of :data:`METHODS`) and exactly the fields of its settings class.

    Returns
    -------
    method : str
    settings : SLSQPSettings or SurrogateSettings
    """
    method = section["method"]
    if method not in METHODS:
        raise ValueError(f"design method must be one of {sorted(METHODS)}, got {method!r}")
    kind = METHODS[method][1]
    fields = set(kind.__dataclass_fields__)
    given = set(section) - {"method"}
    if given != fields:
        raise ValueError(f"{method} settings need exactly {sorted(fields)}; missing {sorted(fields - given)}, "
                         f"unknown {sorted(given - fields)}")
    return method, kind(**{name: section[name] for name in fields})


METHODS = {"slsqp": (slsqp_designs, SLSQPSettings), "surrogate": (surrogate_designs, SurrogateSettings)}


def best_designs(structure: Callable, problems: Sequence[DesignProblem], bounds: Bounds,
                 settings: SLSQPSettings | SurrogateSettings, method: str) -> list[DesignOutcome]:
    """Best designs of a structure for each problem, by a method of :data:`METHODS`.

    Parameters
    ----------
    structure : callable
        X (n, p) -> Metrics of shape (n,), NaN where a design is invalid.
    problems : sequence of DesignProblem
    bounds : Bounds
    settings : SLSQPSettings or SurrogateSettings
    method : str
        ``"slsqp"`` for smooth structures (the linear systems), ``"surrogate"`` for batch
        simulations whose metrics carry switching noise (the semi-active systems).

    Returns
    -------
    list of DesignOutcome
    """
    _check_method("best_designs", METHODS, method, settings)
    return METHODS[method][0](structure, problems, bounds, settings)


def _check_method(caller, table, method, settings):
    """Refuse a method that ``table`` does not hold, or settings not of the method's class (:data:`METHODS`)."""
    if method not in table:
        raise ValueError(f"{caller}: method must be one of {sorted(table)}, got {method!r}")
    kind = METHODS[method][1]
    if not isinstance(settings, kind):
        raise TypeError(f"{caller}: method {method!r} needs {kind.__name__}, got {type(settings).__name__}")


#: The methods whose search of one problem runs on its own as a lockstep body (:func:`best_design_search`).
SEARCHES = {"slsqp": slsqp_search}


def best_design_search(problem: DesignProblem, bounds: Bounds, settings: SLSQPSettings, method: str) -> Callable:
    """One problem's best-design search as a body of :func:`qsusp.search.lockstep.run_lockstep`.

    For searches whose problems are not of one structure (several structures, or designs that the caller extends
    before evaluating them) but whose evaluations should still be batched: ``body(ask)`` asks for the (rcp, dtl,
    sws) of its trial designs and returns the :class:`DesignOutcome` that :func:`best_designs` gives.

    Parameters
    ----------
    problem : DesignProblem
    bounds : Bounds
    settings : SLSQPSettings
    method : str
        A key of :data:`SEARCHES`.

    Returns
    -------
    callable
    """
    _check_method("best_design_search", SEARCHES, method, settings)
    return SEARCHES[method](problem, bounds, settings)


def dtl_floors(structure: Callable[[np.ndarray], Metrics], problems: Sequence[DesignProblem], bounds: Bounds,
               settings: SLSQPSettings | SurrogateSettings, method: str) -> list[DesignOutcome]:
    """The least DTL each problem's structure reaches at its SWS target (why a row cannot be met).

    The same search on the structure with DTL in the objective's place and no DTL limit:
    minimise DTL subject to SWS = target, within the bounds.

    Parameters
    ----------
    structure, problems, bounds, settings, method
        As for :func:`best_designs`.

    Returns
    -------
    list of DesignOutcome
        The least-DTL design of each problem with its true RCP, DTL and SWS; ``targets_met``
        says whether it meets the SWS target (its DTL limit is not applied).
    """
    def dtl_as_objective(X):
        m = structure(X)
        return Metrics(rcp=m.dtl, dtl=np.full(np.shape(m.dtl), 0.5), sws=m.sws)  # DTL slot: always within 1 N

    relaxed = [DesignProblem(f"{p.name} (least DTL)", Targets(p.targets.sws, 1.0, p.targets.sws_rtol, 0.0), p.starts,
                             p.start_labels) for p in problems]
    floors = best_designs(dtl_as_objective, relaxed, bounds, settings, method)
    X = np.array([[o.parameters[name] for name in bounds.names] for o in floors])
    found = np.all(np.isfinite(X), axis=1)
    true = structure(X[found]) if found.any() else None
    outcomes, k = [], 0
    for o, ok in zip(floors, found):
        if ok:
            o = replace(o, rcp=float(np.asarray(true.rcp)[k]), dtl=float(np.asarray(true.dtl)[k]),
                        sws=float(np.asarray(true.sws)[k]))
            k += 1
        outcomes.append(o)
    return outcomes


def dtl_floor_bound(floors: np.ndarray, outcomes: Sequence[DesignOutcome],
                    problems: Sequence[DesignProblem]) -> np.ndarray:
    """The DTL floors made true lower bounds of the table: no design found at a row's SWS lies below its floor.

    The floor search is local, so a design found for another row (or the row's own best design) at the same
    working space can reach a lower DTL than it did; such a design is itself a member of the structure at that
    SWS, so the floor is at most its DTL.

    Parameters
    ----------
    floors : ndarray, shape (n,)
        The searched floors (NaN where none was searched).
    outcomes : sequence of DesignOutcome
        The best design of every row.
    problems : sequence of DesignProblem
        Their targets (the SWS equality and its tolerance).

    Returns
    -------
    ndarray, shape (n,)
    """
    floors = np.array(floors, dtype=float)
    for k, problem in enumerate(problems):
        if not np.isfinite(floors[k]):
            continue
        target = problem.targets
        at_sws = [o.dtl for o in outcomes
                  if np.isfinite(o.sws) and abs(o.sws / target.sws - 1.0) <= target.sws_rtol and np.isfinite(o.dtl)]
        floors[k] = min([floors[k]] + at_sws)
    return floors


def dominates(outcomes: Sequence[DesignOutcome], published: Metrics, rtol: float) -> np.ndarray:
    """Whether each best design dominates its row's published law as simulated by the same evaluator.

    Dominance: the design meets its targets (SWS at the row's target, DTL within the row's limit)
    and its DTL and RCP are no higher than the published law's, within ``rtol``.

    Parameters
    ----------
    outcomes : sequence of DesignOutcome
    published : Metrics
        The published laws' metrics, shape (n,).
    rtol : float

    Returns
    -------
    ndarray of bool, shape (n,)
    """
    rcp, dtl = np.asarray(published.rcp, dtype=float), np.asarray(published.dtl, dtype=float)
    return np.array([bool(o.targets_met and o.rcp <= rcp[k] * (1 + rtol) and o.dtl <= dtl[k] * (1 + rtol))
                     for k, o in enumerate(outcomes)])


def dominance_reasons(outcomes: Sequence[DesignOutcome], published: Metrics, rtol: float,
                      published_parameters: np.ndarray, bounds: Bounds) -> list[str]:
    """Why each best design does not dominate its row's published law (empty where it does).

    Parameters
    ----------
    outcomes : sequence of DesignOutcome
    published : Metrics
        The published laws' metrics by the same evaluator, shape (n,).
    rtol : float
        As for :func:`dominates`.
    published_parameters : ndarray, shape (n, p)
        The published laws, in the order of ``bounds.names``.
    bounds : Bounds
        The searched bounds: a published law outside them is not a member of the searched structure.

    Returns
    -------
    list of str
    """
    rcp, dtl = np.asarray(published.rcp, dtype=float), np.asarray(published.dtl, dtype=float)
    sws = np.asarray(published.sws, dtype=float)
    held = dominates(outcomes, published, rtol)
    reasons = []
    for k, o in enumerate(outcomes):
        if held[k]:
            reasons.append("")
            continue
        why = []
        outside = [name for name, v, lo, hi in zip(bounds.names, published_parameters[k], bounds.lower, bounds.upper)
                   if not lo <= v <= hi]
        if outside:
            why.append(f"the published law lies outside the searched bounds ({', '.join(outside)})")
        if not o.targets_met:
            why.append("the best design does not meet the row's targets")
        if not np.isfinite(rcp[k]):
            why.append("the published law is unstable in this evaluator")
        if np.isfinite(o.dtl) and o.dtl > dtl[k] * (1 + rtol):
            limit = o.details.get("dtl_target_n", np.nan)
            why.append(f"its DTL {o.dtl:.1f} N is above the published law's {dtl[k]:.1f} N as evaluated"
                       + (f", which lies below the row's DTL limit {limit:.1f} N that the best design may use"
                          if np.isfinite(limit) and limit > dtl[k] * (1 + rtol) else ""))
        if np.isfinite(o.rcp) and o.rcp > rcp[k] * (1 + rtol):
            why.append(f"its RCP {o.rcp:.4g} is above the published law's {rcp[k]:.4g} as evaluated")
        target = o.details.get("sws_target_cm", np.nan) / 100.0
        if why and np.isfinite(target) and np.isfinite(sws[k]) and abs(sws[k] / target - 1.0) > rtol:
            why.append(f"the published law itself is at SWS {100 * sws[k]:.4g} cm, not the row's {100 * target:.4g} cm")
        reasons.append("does not dominate the published law: " + "; ".join(why or ["no design found"]))
    return reasons
