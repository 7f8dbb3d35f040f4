"""Slow-active weight searches (chapter 7)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import logging
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleDesignError, UnstableSystemError
from ..io import GAIN_COLUMNS
from ..linear import evaluate
from ..slowactive import SlowActiveLaw, law_settings, optimal_law, slow_active
from .outcome import OUTCOME_COLUMNS, weight_family_outcome
from .tables import COMPARED_COLUMNS, design_table
from .weights import weights_for_targets

if TYPE_CHECKING:
    from collections.abc import Mapping
    from typing import Any
    import numpy.typing as npt
    import pandas as pd
    from ..linear import Band
    from ..road import Road
    from ..vehicle import QuarterCar


__all__ = ["SlowActiveDesign", "slowactive_design_for_targets", "slowactive_search_settings",
           "slowactive_design_table"]

_log = logging.getLogger("qsusp.search")


@dataclass(frozen=True)
class SlowActiveDesign:
    """A slow-active law whose performance-index weights were chosen to meet SWS and DTL targets.

    Attributes
    ----------
    law : SlowActiveLaw
        The optimal law at the weights found (q3 held fixed).
    rcp, dtl, sws : float
        Its frequency-domain performance on the evaluation road (sws in m).
    both_met : bool
        True when both targets are met; False when no optimal law on the searched lines
        meets both, and the design meets the SWS target with the DTL nearest to its target.
    lines : ndarray, shape (n, 5)
        The SWS-meeting law on each line of constant log q1:
        (log q1, log q2, rcp, dtl, sws), NaN where the SWS target was not met.
    evaluations : int
        Optimal laws computed by the search.
    """

    law: SlowActiveLaw
    rcp: float
    dtl: float
    sws: float
    both_met: bool
    lines: np.ndarray
    evaluations: int = 0


def slowactive_design_for_targets(vehicle: QuarterCar, ks: float, cs: float, fc: float, sws_target: float,
                                  dtl_target: float, road: Road, band: Band, road_rate: float,
                                  log_q1_lines: npt.ArrayLike, log_q2_scan: npt.ArrayLike, *, q3: float,
                                  noise_intensity: float, control_weight: float, rtol: float, diff_step: float,
                                  name: str | None = None, **options: Any) -> SlowActiveDesign:
    """Weights (q1, q2; q3 fixed) whose optimal law has the given SWS and DTL on the evaluation road.

    Each trial optimises the law (:func:`optimal_law`, started from the last converged
    gains) and evaluates it with :func:`qsusp.linear.evaluate` on ``road`` and ``band``.
    The search runs in two stages, both by :func:`weights_for_targets`:

    1. on each line of constant log q1, the log q2 whose law meets the SWS target (a
       one-equation root find, started from the best of ``log_q2_scan`` on the first
       line and from the previous line's answer on the others); this traces the family
       of optimal laws with the target SWS, and its DTL along log q1;
    2. wherever that DTL crosses its target between two adjacent lines, the two-equation
       root find in (log q1, log q2) from the interpolated point. Of several solutions
       (the family can fold) the one of least RCP is kept.

    If the DTL never crosses its target (the optimal laws of this SWS all have lower, or
    all higher, DTL than the target: a published law that they all beat, say), the
    line's law with the DTL nearest to the target is returned with ``both_met`` False.

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs, fc : float
    sws_target : float
        R.m.s. working space, m.
    dtl_target : float
        R.m.s. dynamic tyre load, N.
    road : Road
        Evaluation road (chapter 3 spectrum).
    band : Band
    road_rate : float
        1/tau of the optimisation road (eq 7.4).
    log_q1_lines : array_like
        log q1 of the lines of stage 1, increasing.
    log_q2_scan : array_like
        Candidate log q2 starts of the first line's search.
    q3 : float
        Fixed weight on the body force (config ``slowactive.body_force_weight``).
    noise_intensity, control_weight : float
        Of the optimisation road and on the demand (:func:`qsusp.slowactive.law_settings`).
    rtol, diff_step : float
        Accepted |log(metric / target)| and relative finite-difference step of both stages' root finds
        (config ``slowactive.design_rtol``, ``slowactive.design_diff_step``).
    name : str, optional
        Used in errors.
    **options
        Passed to :func:`optimal_law` (``form``, ``gtol``, ...).

    Returns
    -------
    SlowActiveDesign

    Raises
    ------
    InfeasibleDesignError
        If the SWS target is met on no line.
    """
    name = name or f"slow-active Ks={ks:g} Cs={cs:g} fc={fc:g} Hz, SWS={100 * sws_target:g} cm, DTL={dtl_target:g} N"
    targets = np.array([sws_target, dtl_target], dtype=float)
    trials = _LawTrials(vehicle, ks, cs, fc, q3, road_rate, noise_intensity, control_weight, road, band, name, options)
    solver = {"rtol": rtol, "diff_step": diff_step}
    lines = _sws_lines(trials, log_q1_lines, log_q2_scan, targets, name, solver)
    ok = np.isfinite(lines[:, 1])
    if not np.any(ok):
        raise InfeasibleDesignError(name, f"SWS target not met on any line of log q1 in {list(log_q1_lines)}")
    valid = lines[ok]
    solutions = _dtl_crossings(trials, valid, targets, name, solver)
    if solutions:
        log_w = min(solutions, key=lambda s: s[0])[1]
    else:
        log_w = valid[int(np.argmin(np.abs(np.log(valid[:, 3] / dtl_target)))), :2]
    trials.last_gains = None
    law = trials.law_at(log_w)
    m = evaluate(slow_active(vehicle, ks, cs, law.gains, fc, options["filter_damping"], name=name), road, band)
    return SlowActiveDesign(law=law, rcp=float(m.rcp), dtl=float(m.dtl), sws=float(m.sws),
                            both_met=bool(solutions), lines=lines, evaluations=trials.evaluations)


class _LawTrials:
    """The optimal law of trial log-weights (log q1, log q2; q3 fixed), warm-started from the last converged
    gains (cold from the passive system when that fails), and its (SWS, DTL, RCP) on the evaluation road."""

    def __init__(self, vehicle, ks, cs, fc, q3, road_rate, noise_intensity, control_weight, road, band, name,
                 options):
        self.vehicle, self.ks, self.cs, self.fc, self.q3 = vehicle, ks, cs, fc, q3
        self.road_rate, self.noise_intensity, self.control_weight = road_rate, noise_intensity, control_weight
        self.road, self.band, self.name, self.options = road, band, name, options
        self.last_gains = None
        self.evaluations = 0

    def law_at(self, log_w):
        self.evaluations += 1
        if not np.all(np.abs(log_w) < 700):
            raise InfeasibleDesignError(self.name, f"log-weights {log_w} out of range")
        weights = (float(np.exp(log_w[0])), float(np.exp(log_w[1])), float(self.q3))
        problem = (self.vehicle, self.ks, self.cs, self.fc, weights, self.road_rate, self.noise_intensity,
                   self.control_weight)
        law = None
        if self.last_gains is not None:
            try:
                law = optimal_law(*problem, start=self.last_gains, **self.options)
            except UnstableSystemError:
                law = None
        if law is None or not law.converged:
            # cold start from the passive system
            law = optimal_law(*problem, **self.options)
        if not law.converged:
            raise InfeasibleDesignError(self.name, f"law at q = {weights} did not converge "
                                                   f"(relative gradient {law.relative_grad:.3g})")
        self.last_gains = law.gains
        return law

    def metrics_of(self, log_w):
        law = self.law_at(np.asarray(log_w, dtype=float))
        m = evaluate(slow_active(self.vehicle, self.ks, self.cs, law.gains, self.fc, self.options["filter_damping"],
                                 name=self.name), self.road, self.band)
        return np.array([float(m.sws), float(m.dtl), float(m.rcp)])


def _sws_lines(trials, log_q1_lines, log_q2_scan, targets, name, solver):
    """Stage 1 of :func:`slowactive_design_for_targets`: the SWS-meeting law on each line of constant log q1.

    Returns rows (log q1, log q2, RCP, DTL, SWS), NaN where the line has no such law.
    """
    sws_target = targets[0]
    lines, log_q2 = [], None
    for log_q1 in np.asarray(log_q1_lines, dtype=float):
        if log_q2 is None:
            misfit = []
            for candidate in np.asarray(log_q2_scan, dtype=float):
                try:
                    misfit.append(abs(np.log(trials.metrics_of([log_q1, candidate])[0] / sws_target)))
                except InfeasibleDesignError:
                    misfit.append(np.inf)
            log_q2 = float(np.asarray(log_q2_scan, dtype=float)[int(np.argmin(misfit))])
        try:
            found = weights_for_targets(lambda lw: trials.metrics_of([log_q1, lw[0]])[:1], targets[:1], [log_q2],
                                        f"{name} (SWS only, log q1={log_q1:g})", **solver)
        except InfeasibleDesignError:
            lines.append([log_q1, np.nan, np.nan, np.nan, np.nan])
            continue
        log_q2 = float(found.log_weights[0])
        sws, dtl, rcp = trials.metrics_of([log_q1, log_q2])
        lines.append([log_q1, log_q2, rcp, dtl, sws])
    return np.array(lines)


def _dtl_crossings(trials, valid, targets, name, solver):
    """Stage 2 of :func:`slowactive_design_for_targets`: two-equation root finds where the DTL of the SWS-meeting laws
    crosses its target between adjacent lines; (RCP, log-weights) of each solution."""
    solutions = []
    excess = np.log(valid[:, 3] / targets[1])
    for i in np.flatnonzero(np.sign(excess[:-1]) != np.sign(excess[1:])):
        w = excess[i] / (excess[i] - excess[i + 1])
        start = (1 - w) * valid[i, :2] + w * valid[i + 1, :2]
        try:
            search = weights_for_targets(lambda lw: trials.metrics_of(lw)[:2], targets, start, name, **solver)
        except InfeasibleDesignError:
            continue
        solutions.append((trials.metrics_of(search.log_weights)[2], search.log_weights))
    return solutions


def slowactive_search_settings(section: Mapping, road: Mapping) -> dict:
    """Keyword arguments of :func:`slowactive_design_for_targets` from the config, built once.

    Parameters
    ----------
    section : mapping
        The config's ``slowactive``: the keys of :func:`qsusp.slowactive.law_settings`, ``log_q1_lines``,
        ``log_q2_scan``, ``body_force_weight`` (q3), ``design_rtol`` and ``design_diff_step``.
    road : mapping
        ``roughness`` and ``speed`` of the road.

    Returns
    -------
    dict
    """
    return dict(law_settings(section, road), log_q1_lines=section["log_q1_lines"], log_q2_scan=section["log_q2_scan"],
                q3=section["body_force_weight"], rtol=section["design_rtol"], diff_step=section["design_diff_step"])


def slowactive_design_table(vehicle: QuarterCar, thesis: pd.DataFrame, fc: float, road: Road, band: Band,
                            settings: dict) -> pd.DataFrame:
    """Table 7.1 by the thesis's method: for each row's printed Ks and Cs, the weights (q1, q2; q3 fixed) whose
    optimal law meets the row's SWS and DTL, or, where none does, its SWS with the DTL nearest to the row's.

    Parameters
    ----------
    vehicle : QuarterCar
    thesis : DataFrame
        Table 7.1 as published (``group, no, ks, cs, sws_cm, dtl_n`` ...).
    fc : float
        Actuator bandwidth of the table, Hz.
    road, band
        The evaluation road and band.
    settings : dict
        :func:`slowactive_search_settings`.

    Returns
    -------
    DataFrame
        :func:`qsusp.search.design_table` of the rows, with the printed ``ks, cs``, ``relative_grad`` of the law
        and the range of DTL over the optimal laws that meet the row's SWS (``dtl_n_family_min``, ``_max``).
    """
    def solve_row(row):
        name = f"Table 7.1 row {row['group']}{row['no']}"
        clock = time.perf_counter()
        try:
            d = slowactive_design_for_targets(vehicle, row["ks"], row["cs"], fc, row["sws_cm"] / 100.0, row["dtl_n"],
                                              road, band, name=name, **settings)
        except InfeasibleDesignError as exc:  # another car or road: the row's working space may be out of reach
            _log.warning("%s", exc)
            return weight_family_outcome(name, dict.fromkeys(["q1", "q2", "q3", *GAIN_COLUMNS], np.nan), np.nan,
                                         np.nan, np.nan, False, exc.reason, 0, time.perf_counter() - clock,
                                         status="infeasible")
        _log.info("%s: q = %s, gains %s, RCP %.3f (thesis %.3f), DTL %.1f, SWS %.3f cm, both targets met: %s", name,
                  np.array2string(np.array(d.law.weights), precision=4), np.round(d.law.gains, 4), d.rcp, row["rcp"],
                  d.dtl, 100 * d.sws, d.both_met)
        return weight_family_outcome(
            name, {"q1": d.law.weights[0], "q2": d.law.weights[1], "q3": d.law.weights[2],
                   **dict(zip(GAIN_COLUMNS, d.law.gains))},
            d.rcp, d.dtl, d.sws, d.both_met, "" if d.both_met else "no optimal law meets both targets: the design "
            "meets the SWS with the DTL nearest to the row's", d.evaluations, time.perf_counter() - clock,
            # range of DTL over the optimal laws meeting the row's SWS (one per line of constant q1)
            {"relative_grad": d.law.relative_grad, "dtl_n_family_min": np.nanmin(d.lines[:, 3]),
             "dtl_n_family_max": np.nanmax(d.lines[:, 3])})

    columns = ["group", "no", "ks", "cs", "q1", "q2", "q3", *COMPARED_COLUMNS, *OUTCOME_COLUMNS, "relative_grad",
               "dtl_n_family_min", "dtl_n_family_max"]
    return design_table(thesis, solve_row, carried=["ks", "cs"], columns=columns)
