"""The row loop of every best-design table (``table_<t>_best.csv``), written once: a best-design method
(:data:`qsusp.search.METHODS`) on every row's :class:`DesignProblem`, each unmet row's DTL floor, the table."""

from __future__ import annotations

from typing import TYPE_CHECKING

import logging

import numpy as np

from ..io import best_design_table
from ..linear import Metrics
from .best import best_designs, dtl_floors

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping, Sequence
    import numpy.typing as npt
    import pandas as pd
    from ..vehicle import QuarterCar
    from .outcome import DesignOutcome
    from .problems import Bounds, DesignProblem
    from .slsqp import SLSQPSettings
    from .surrogate import SurrogateSettings


__all__ = ["best_problems", "best_table", "published_metrics", "semiactive_best_table", "judge_against_published"]

_log = logging.getLogger("qsusp.search")


def best_table(thesis: pd.DataFrame, problems: Sequence[DesignProblem], notes: Sequence[str],
               structures: Callable | Sequence[Callable], bounds: Bounds, settings: SLSQPSettings | SurrogateSettings,
               method: str, parameters: Sequence[str], weight_family: pd.DataFrame | None = None,
               fixed: Sequence[str] = (), dominance_rtol: float | None = None,
               published: Metrics | None = None) -> tuple:
    """A best-designs table (``table_<t>_best.csv``): the least-RCP design of every row, and the DTL floors.

    Parameters
    ----------
    thesis : DataFrame
        The published table.
    problems : sequence of DesignProblem
        One per row (:func:`qsusp.search.table_problems`).
    notes : sequence of str
        Per row, the corrected target (empty if the printed one is used).
    structures : callable or sequence of callable
        One structure for every row (then all rows are searched in one call of the method, as the batched
        surrogate wants), or one structure per row (each row searched on its own).
    bounds : Bounds
    settings : SLSQPSettings or SurrogateSettings
    method : str
        A key of :data:`qsusp.search.METHODS`.
    parameters : sequence of str
        The design's parameter columns.
    weight_family : DataFrame, optional
        The thesis-method designs of the same table (their RCP is reported beside).
    fixed : sequence of str, optional
        Published columns held fixed in every row's structure (the printed ``ks, cs`` of Table 7.1).
    dominance_rtol : float, optional
        Where given (the config's ``best.dominance_rtol``), each row's published law is evaluated by the row's own
        structure and the table judged against it (:func:`judge_against_published`).
    published : Metrics, optional
        With ``dominance_rtol``: the published laws' metrics where the caller has them already (the rows' targets
        were set from them, :func:`best_problems`); evaluated here (:func:`published_metrics`) where not.

    Returns
    -------
    frame : DataFrame
        The table, then ``dtl_floor_n``: the least DTL the row's structure reaches at the row's SWS, where the row
        is not met (NaN where it is); with ``dominance_rtol``, the published laws' metrics and
        ``dominates_published`` last.
    outcomes : list of DesignOutcome
        One per row, in the table's order.
    """
    if callable(structures):
        outcomes = best_designs(structures, problems, bounds, settings, method)
        unmet = [k for k, o in enumerate(outcomes) if not o.targets_met]
        floors = np.full(len(outcomes), np.nan)
        if unmet:  # all unmet rows in one search
            floors[unmet] = [o.dtl for o in dtl_floors(structures, [problems[k] for k in unmet], bounds, settings,
                                                       method)]
        floors = list(floors)
    else:
        structures = list(structures)
        outcomes = [best_designs(structure, [problem], bounds, settings, method)[0]
                    for structure, problem in zip(structures, problems)]
        floors = [dtl_floors(structure, [problem], bounds, settings, method)[0].dtl if not o.targets_met
                  else float("nan") for structure, problem, o in zip(structures, problems, outcomes)]
    for o in outcomes:
        _log.info("%s: %s, RCP %.4f, DTL %.1f N, SWS %.4f cm, from %s, %d designs in %.2f s%s%s", o.name, o.status,
                  o.rcp, o.dtl, 100 * o.sws, o.start, o.evaluations, o.seconds,
                  f", on bound {o.on_bound}" if o.on_bound else "", f": {o.reason}" if o.reason else "")
    frame = best_design_table(thesis, outcomes, notes, parameters, fixed=list(fixed), weight_family=weight_family)
    frame["dtl_floor_n"] = floors
    if dominance_rtol is not None:
        X = thesis[list(parameters)].to_numpy(float)
        published = published_metrics(structures, X) if published is None else published
        frame = judge_against_published(frame, outcomes, published, X, bounds, dominance_rtol)
    return frame, outcomes


def published_metrics(structures: Callable | Sequence[Callable], X: npt.ArrayLike) -> Metrics:
    """The published laws' metrics, each row's law by its row's structure.

    Parameters
    ----------
    structures : callable or sequence of callable
        As for :func:`best_table`: one structure for every row, or one per row.
    X : array_like, shape (n, p)
        The published laws, one row per table row, in the structure's parameter order.

    Returns
    -------
    Metrics
        Shape (n,).
    """
    X = np.asarray(X, dtype=float)
    if callable(structures):
        return structures(X)
    rows = [structure(X[k:k + 1]) for k, structure in enumerate(structures)]  # one evaluation per row
    return Metrics(**{c: np.concatenate([np.asarray(getattr(m, c), dtype=float).reshape(-1) for m in rows])
                      for c in ("rcp", "dtl", "sws")})


def semiactive_best_table(vehicle: QuarterCar, family: str, profiles: npt.ArrayLike, sample_rate: float,
                          thesis: pd.DataFrame, weight_family: pd.DataFrame, best: Mapping, table: str, bounds: Bounds,
                          settings: SurrogateSettings, method: str, parameters: Sequence[str],
                          simulation: Mapping) -> pd.DataFrame:
    """A semi-active best-designs table (Tables 6.1-6.3): :func:`best_table` on the batch simulation of the
    table's law family (every row and start in one simulation per iteration), judged against the published laws as
    this simulator runs them.

    Where a published law simulates at another DTL than printed (by more than the print's rounding, 0.5 N), that
    DTL is the row's target: the fair comparison is in one simulator (the printed value comes from the thesis's
    own), so that a best design meeting its row dominates the published law as simulated (``target_note`` says
    so). Rows not met get the least DTL the family reaches at their SWS, never above a design of the table found at
    that working space (:func:`qsusp.search.dtl_floor_bound`).

    Parameters
    ----------
    vehicle : QuarterCar
    family : str
        The table's law family (:data:`qsusp.semiactive.TABLE_FAMILIES`).
    profiles, sample_rate
        The road profiles (:func:`qsusp.semiactive.profile_arrays`).
    thesis : DataFrame
        The published table.
    weight_family : DataFrame
        The thesis-method designs of the same table (a met one is a start).
    best : mapping
        The config's ``best`` section: ``sws_rtol``, ``dtl_rtol``, ``corrected_targets``, ``starts``,
        ``confidence`` (level of the RCP interval over the road ensembles) and ``dominance_rtol``.
    table : str
        ``"table_6_1"`` ...
    bounds, settings, method, parameters
        As for :func:`best_table`.
    simulation : mapping
        Keywords of :func:`qsusp.semiactive.simulate` (lag, time_constant, substeps, transient, band).

    Returns
    -------
    DataFrame
        The table, with ``rcp_ci_pct`` (half-width of the interval, % of the RCP) and ``off_fraction`` after
        ``seconds``, then ``dtl_floor_n``, the published law as simulated (``rcp_published_sim``,
        ``dtl_published_sim_n``, ``sws_published_sim_cm``) and ``dominates_published``.
    """
    from .. import semiactive as sa  # the compiled simulator, loaded only where a semi-active table is searched
    from .best import dtl_floor_bound
    from .problems import ensemble_ci_pct

    structure = sa.law_structure(vehicle, family, profiles, sample_rate, **simulation)
    published = structure(thesis[list(parameters)].to_numpy(float))
    # beyond the print's rounding (0.5 N), in either direction
    problems, notes = _retargeted_problems(thesis, parameters, weight_family, best, table, published,
                                           lambda target, dtl: abs(dtl - target) > 0.5,
                                           "the published law as simulated here")
    frame, outcomes = best_table(thesis, problems, notes, structure, bounds, settings, method, parameters,
                                 weight_family=weight_family)
    frame["dtl_floor_n"] = dtl_floor_bound(frame["dtl_floor_n"].to_numpy(float), outcomes, problems)
    # the chosen laws once more, for their ensemble confidence intervals and off fractions
    gains = np.array([[o.parameters[g] for g in parameters] for o in outcomes])
    found = np.all(np.isfinite(gains), axis=1)
    ci, off = np.full(len(outcomes), np.nan), np.full(len(outcomes), np.nan)
    if found.any():
        result = sa.simulate(vehicle, sa.semiactive_law(gains[found], family), profiles, sample_rate, **simulation)
        ci[found] = ensemble_ci_pct(result.ensemble.rcp, best["confidence"])
        off[found] = result.off_fraction
    frame.insert(frame.columns.get_loc("seconds") + 1, "rcp_ci_pct", ci)
    frame.insert(frame.columns.get_loc("rcp_ci_pct") + 1, "off_fraction", off)
    return judge_against_published(frame, outcomes, published, thesis[list(parameters)].to_numpy(float), bounds,
                                   best["dominance_rtol"])


def judge_against_published(frame: pd.DataFrame, outcomes: Sequence[DesignOutcome], published: Metrics,
                            published_parameters: npt.ArrayLike, bounds: Bounds, rtol: float) -> pd.DataFrame:
    """The published laws as the same evaluator gives them, and whether each best design dominates its row's.

    Dominance (:func:`qsusp.search.dominates`): the design meets its targets and has DTL and RCP no higher than
    the published law's, within ``rtol``. Where it does not, ``reason`` says why
    (:func:`qsusp.search.dominance_reasons`).

    Parameters
    ----------
    frame : DataFrame
        A best-designs table (one row per outcome).
    outcomes : sequence of DesignOutcome
    published : Metrics
        The published laws' metrics by the row's own structure, shape (n,).
    published_parameters : ndarray, shape (n, p)
        The published laws, in the order of ``bounds.names``.
    bounds : Bounds
    rtol : float
        The config's ``best.dominance_rtol``.

    Returns
    -------
    DataFrame
        ``frame`` with ``rcp_published_sim``, ``dtl_published_sim_n``, ``sws_published_sim_cm`` and
        ``dominates_published`` last.
    """
    from .best import dominance_reasons, dominates

    frame = frame.copy()
    frame["rcp_published_sim"], frame["dtl_published_sim_n"] = published.rcp, published.dtl
    frame["sws_published_sim_cm"] = 100 * np.asarray(published.sws, dtype=float)
    frame["dominates_published"] = dominates(outcomes, published, rtol)
    why = dominance_reasons(outcomes, published, rtol, np.asarray(published_parameters, dtype=float), bounds)
    frame["reason"] = ["; ".join(r for r in (str(old) if isinstance(old, str) else "", new) if r)
                       for old, new in zip(frame["reason"], why)]
    return frame


def best_problems(thesis: pd.DataFrame, weight_family: pd.DataFrame, best: Mapping, table: str,
                  published: Metrics | None = None) -> tuple:
    """The rows' problems of a best-designs table from the config's ``best`` section.

    Where the published laws are given and one of them, evaluated here, uses less DTL than its row's target by
    more than the dominance tolerance (Table 7.1 (c)1: its printed law sits at 2.25 cm, not 2.5, and 818.7 N, not
    823), that DTL is the row's target (``target_note`` says so): a best design may not buy its RCP with more tyre
    load than the law it is compared with, so that a design meeting its row dominates the published law.

    Parameters
    ----------
    thesis : DataFrame
        The published table.
    weight_family : DataFrame
        The thesis-method designs of the same table (a met one is a start).
    best : mapping
        The config's ``best``: ``sws_rtol``, ``dtl_rtol``, ``corrected_targets`` and ``starts`` (``spread``,
        ``sigma``, ``seed``).
    table : str
        ``"table_5_1"`` ...
    published : Metrics, optional
        The published laws' metrics by the rows' structures (:func:`published_metrics`), shape (n,); with it,
        ``best`` also holds ``dominance_rtol``.

    Returns
    -------
    problems : list of DesignProblem
    notes : list of str
        As :func:`qsusp.search.table_problems`.
    """
    from ..io import GAIN_COLUMNS

    return _retargeted_problems(thesis, GAIN_COLUMNS, weight_family, best, table, published,
                                lambda target, dtl: target > dtl * (1 + best["dominance_rtol"]),
                                "the published law as evaluated here uses less")


def _retargeted_problems(thesis: pd.DataFrame, parameters: Sequence[str], weight_family: pd.DataFrame | None,
                         best: Mapping, table: str, published: Metrics | None, retarget: Callable[[float, float], bool],
                         why: str) -> tuple:
    """The rows' problems, the DTL target of a row replaced by its published law's DTL where
    ``retarget(target, published DTL)`` holds (its note gives ``why`` in place of the errata's reason)."""
    from .problems import Targets, corrections_for, table_problems

    corrections, retargeted = corrections_for(best["corrected_targets"], table), set()
    if published is not None:
        for k, (_, row) in enumerate(thesis.iterrows()):
            key, dtl = (row["group"], int(row["no"])), float(published.dtl[k])
            if retarget(corrections.get(key, {}).get("dtl_n", row["dtl_n"]), dtl):
                corrections[key] = corrections.get(key, {}) | {"dtl_n": round(dtl, 1)}
                retargeted.add(key)
    starts = best["starts"]
    problems, notes = table_problems(
        thesis, parameters, lambda sws, dtl: Targets(sws, dtl, best["sws_rtol"], best["dtl_rtol"]), corrections,
        weight_family, starts["spread"], starts["sigma"], starts["seed"], table=table)
    notes = [note.replace("(errata)", f"({why})") if (row["group"], int(row["no"])) in retargeted else note
             for note, (_, row) in zip(notes, thesis.iterrows())]
    return problems, notes
