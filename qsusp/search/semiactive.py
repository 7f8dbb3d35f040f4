"""Semi-active weight searches (chapter 6): the parent active law whose semi-active version meets an SWS
and a DTL."""

from __future__ import annotations

from typing import TYPE_CHECKING

import logging
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleDesignError
from ..io import GAIN_COLUMNS
from ..optimal import quarter_car_full_state, quarter_car_limited_state
from .outcome import weight_family_outcome
from .tables import design_table
from .weights import sweep_distances, weights_for_targets

if TYPE_CHECKING:
    from collections.abc import Mapping
    from typing import Any
    import numpy.typing as npt
    import pandas as pd
    from ..vehicle import QuarterCar


__all__ = ["SemiActiveDesign", "semiactive_design_start", "semiactive_design_for_targets", "semiactive_design_starts",
           "semiactive_design_table"]

_log = logging.getLogger("qsusp.search")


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


def semiactive_design_start(log_q: np.ndarray, sws: np.ndarray, dtl: np.ndarray, sws_target: float,
                            dtl_target: float) -> tuple:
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
    nearest = int(np.argmin(sweep_distances(np.column_stack([sws, dtl]), [sws_target, dtl_target])))
    start = LinearNDInterpolator(points, log_q)(target[None, :])[0]
    if np.all(np.isfinite(start)):
        return start, True, nearest
    return np.asarray(log_q, dtype=float)[nearest], False, nearest


def semiactive_design_for_targets(vehicle: QuarterCar, family: str, profiles: npt.ArrayLike, sample_rate: float,
                                  sws_target: float, dtl_target: float, log_q0: npt.ArrayLike, *, speed: float,
                                  form: str, gtol: float, rtol: float, diff_step: float, noise_intensity: float,
                                  alpha: float | None = None, K0: npt.ArrayLike | None = None,
                                  name: str = "semi-active design", **simulation: Any) -> SemiActiveDesign:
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
    form : str
        Limited-state measurement form.
    alpha : float, optional
        Hac's road constant (required by the "separate" form).
    K0 : array_like, optional
        Starting gain of the first limited-state optimisation (u = -K g).
    gtol : float
        Convergence tolerance of each parent limited-state optimisation (config
        ``semiactive.design.parent_gtol``).
    noise_intensity : float
        Of the parent laws' index (config ``active.noise_intensity``; their gains do not depend on it).
    rtol, diff_step : float
        Accepted |log(metric / target)| and the relative finite-difference step (config
        ``semiactive.design.rtol``, ``semiactive.design.diff_step``).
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
                return quarter_car_full_state(vehicle, q1, q2, noise_intensity, name=name)
            law = quarter_car_limited_state(vehicle, q1, q2, form, warm["K"], noise_intensity, alpha=alpha, speed=speed,
                                            gtol=gtol,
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


def semiactive_design_starts(sweep: pd.DataFrame, sws_target: float, dtl_target: float, starts: int) -> tuple:
    """The starts of a row's searches: the interpolated start, then the sweep points nearest the targets on other
    q1 lines (the weights-to-metrics map folds, so one start can miss the best comfort).

    Parameters
    ----------
    sweep : DataFrame
        The parent family's sweep (``q1, q2, sws_cm, dtl_n``), index 0..n-1.
    sws_target, dtl_target : float
        m and N.
    starts : int
        Searches per row (config ``semiactive.design.starts``).

    Returns
    -------
    inside : bool
        Whether the targets are inside the sweep's (SWS, DTL) hull.
    nearest : int
        Sweep row nearest to the targets.
    candidates : list of (ndarray, int)
        Starting log(q1, q2) and the sweep row whose gains warm-start the parent law.
    """
    log_q = np.log(sweep[["q1", "q2"]].to_numpy())
    start, inside, nearest = semiactive_design_start(log_q, sweep["sws_cm"] / 100.0, sweep["dtl_n"], sws_target,
                                                     dtl_target)
    distance = sweep_distances(sweep[["sws_cm", "dtl_n"]].to_numpy(), [100.0 * sws_target, dtl_target])
    per_line = sweep.assign(distance=distance).sort_values("distance").groupby("q1", sort=False).head(1)
    others = [i for i in per_line.index if i != nearest][: starts - 1]
    return inside, nearest, [(start, nearest)] + [(log_q[i], i) for i in others]


def semiactive_design_table(vehicle: QuarterCar, family: str, profiles: npt.ArrayLike, sample_rate: float,
                            thesis: pd.DataFrame, sweep: pd.DataFrame, table: str, *, speed: float, form: str,
                            alpha: float, noise_intensity: float, design: Mapping, simulation: Mapping) -> pd.DataFrame:
    """One of Tables 6.1-6.3 by the thesis's method: for each row, the parent law whose semi-active version meets
    the row's SWS and DTL; of the searches from several starts the best comfort is kept.

    Parameters
    ----------
    vehicle : QuarterCar
    family : str
        The table's law family (:data:`qsusp.semiactive.TABLE_FAMILIES`).
    profiles, sample_rate
        The road profiles (:func:`qsusp.semiactive.profile_arrays`).
    thesis : DataFrame
        The published table.
    sweep : DataFrame
        The family's sweep (``q1, q2, sws_cm, dtl_n, rcp, k1..k4``).
    table : str
        Printed name for the rows (``"Table 6.2"``).
    speed : float
        U of the parent laws' Hac road.
    form, alpha, noise_intensity
        The parent limited-state laws' measurement form, Hac constant and noise intensity (config ``active``).
    design : mapping
        The config's ``semiactive.design``: ``rtol``, ``diff_step``, ``starts``, ``parent_gtol``.
    simulation : mapping
        Keywords of :func:`qsusp.semiactive.simulate` (lag, time_constant, substeps, transient, band).

    Returns
    -------
    DataFrame
        :func:`qsusp.search.design_table` of the rows, with ``off_fraction``, the ensemble spreads (%), the number
        of solutions and the nearest sweep law (``nearest_q1`` ...); a row without a design gets its status
        ``outside family`` (targets outside the sweep's range) or ``not met``.
    """
    sweep = sweep.reset_index(drop=True)

    def solve_row(row):
        name = f"{table} system {row['no']}({row['group']})"
        targets = (row["sws_cm"] / 100.0, row["dtl_n"])
        inside, nearest, candidates = semiactive_design_starts(sweep, *targets, design["starts"])
        clock = time.perf_counter()
        designs, failures = [], []
        if inside:
            for start, i in candidates:
                K0 = None if family == "full_state" else -sweep.loc[i, GAIN_COLUMNS].to_numpy(dtype=float)
                try:
                    designs.append(semiactive_design_for_targets(
                        vehicle, family, profiles, sample_rate, *targets, start, speed=speed, form=form, alpha=alpha,
                        K0=K0, gtol=design["parent_gtol"], rtol=design["rtol"], diff_step=design["diff_step"],
                        noise_intensity=noise_intensity,
                        name=name, **simulation))
                except InfeasibleDesignError as exc:
                    failures.append(str(exc))
        else:
            failures.append(f"{name}: targets outside the (SWS, DTL) range of the parent family's converged laws")
        closest = sweep.loc[nearest]
        nearest_columns = {f"nearest_{c}": closest[c] for c in ("q1", "q2", "sws_cm", "dtl_n", "rcp")}
        evaluations = sum(x.search.evaluations for x in designs)
        if designs:
            d = min(designs, key=lambda x: float(x.result.metrics.rcp))  # the map folds: keep the best comfort
            m = d.result
            outcome = weight_family_outcome(
                name, {"q1": d.q1, "q2": d.q2, **dict(zip(GAIN_COLUMNS, d.gains))}, m.metrics.rcp, m.metrics.dtl,
                m.metrics.sws, True, "", evaluations, time.perf_counter() - clock,
                {"off_fraction": float(m.off_fraction), "rcp_spread_pct": 100 * float(m.spread.rcp),
                 "dtl_spread_pct": 100 * float(m.spread.dtl), "sws_spread_pct": 100 * float(m.spread.sws),
                 "solutions": len(designs), **nearest_columns})
        else:  # no design: the sweep law nearest to the targets shows how close the family comes
            outcome = weight_family_outcome(
                name, dict.fromkeys(["q1", "q2", *GAIN_COLUMNS], np.nan), np.nan, np.nan, np.nan, False, failures[0],
                evaluations, time.perf_counter() - clock,
                {"off_fraction": np.nan, "rcp_spread_pct": np.nan, "dtl_spread_pct": np.nan,
                 "sws_spread_pct": np.nan, "solutions": 0, **nearest_columns},
                status="outside family" if not inside else "not met")
        _log.info("%s: %s %s (%d solutions, RCP %s) in %.2f s", name, outcome.status, outcome.reason[:200],
                  len(designs), [round(float(x.result.metrics.rcp), 3) for x in designs], outcome.seconds)
        return outcome

    return design_table(thesis, solve_row)
