"""Active designs (chapter 5): the full- and limited-state laws that meet a row's SWS and DTL."""

from __future__ import annotations

from typing import TYPE_CHECKING

import logging
import time
from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleDesignError
from ..io import GAIN_COLUMNS
from ..linear import evaluate
from ..optimal import law_model, quarter_car_law
from .outcome import weight_family_outcome
from .tables import design_table
from .weights import WeightSearch, nearest_sweep_point, weights_for_targets

if TYPE_CHECKING:
    from collections.abc import Mapping
    import numpy.typing as npt
    import pandas as pd
    from ..linear import Band, Metrics
    from ..optimal import QuarterCarLaw
    from ..road import Road
    from ..vehicle import QuarterCar


_log = logging.getLogger("qsusp.search")

__all__ = ["ActiveDesign", "active_law_metrics", "active_design_for_targets", "active_row_design",
           "active_design_table", "active_design_at"]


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


def active_law_metrics(vehicle: QuarterCar, law: QuarterCarLaw, road: Road, band: Band, name: str) -> Metrics:
    """Frequency-domain Metrics of a :class:`qsusp.optimal.QuarterCarLaw` on the two-mass car.

    Parameters
    ----------
    vehicle : QuarterCar
    law : QuarterCarLaw
        The active law (its gains, N/m and N s/m, and whether they feed back road-relative displacements).
    road : Road
        The evaluation road (any batch shape).
    band : Band
        The analysis lines, Hz.
    name : str
        The closed loop's name (in an unstable design's message).

    Returns
    -------
    Metrics
        RCP (m/s^2), DTL (N) and SWS (m) of the closed loop on each road.
    """
    return evaluate(law_model(vehicle, law, name=name), road, band)


def active_design_for_targets(vehicle: QuarterCar, road: Road, band: Band, sws_target: float, dtl_target: float,
                              log_q0: npt.ArrayLike, *, kind: str, form: str, rtol: float, diff_step: float,
                              q_bounds: tuple[float, float], noise_intensity: float, gtol: float,
                              K0: npt.ArrayLike | None = None, alpha: float | None = None, name: str = "active design",
                              closest: bool = False) -> ActiveDesign:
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
    form : str
        Measurement form of the limited-state law (:data:`qsusp.optimal.MEASUREMENT_FORMS`).
    K0 : array_like, optional
        Starting gain of the limited-state optimisation (u = -K g); each trial warm-starts
        from the previous converged gain.
    alpha : float, optional
        Hac's road constant of the "separate" form (required by it).
    name : str, optional
    rtol : float
        Accepted |log(metric / target)| (config ``active.design_tolerance``).
    diff_step : float
        Relative finite-difference step in log(q1, q2) (config ``active.design_diff_step``).
    q_bounds : (float, float)
        Range of both weights for the least-squares search and the closest point (config ``active.q_bounds``):
        it decides which closest design a row that cannot be met reports.
    noise_intensity, gtol : float
        Of the optimal laws (:func:`qsusp.optimal.quarter_car_law`; ``J`` is the index at this noise intensity).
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
        law = quarter_car_law(vehicle, q1, q2, kind, form, start["K"], alpha=alpha, speed=road.speed, name=name,
                              noise_intensity=noise_intensity, gtol=gtol)
        if kind == "limited":
            start["K"] = law.K
        return law

    def metrics(log_q):
        m = active_law_metrics(vehicle, law_of(log_q), road, band, name=name)
        return np.array([float(m.sws), float(m.dtl)])

    bounds = (np.log([q_bounds[0]] * 2), np.log([q_bounds[1]] * 2))
    search = weights_for_targets(metrics, [sws_target, dtl_target], log_q0, name, rtol=rtol, diff_step=diff_step,
                                 bounds=bounds, closest=closest)
    law = law_of(search.log_weights)
    m = active_law_metrics(vehicle, law, road, band, name=name)
    q1, q2 = search.weights
    return ActiveDesign(float(q1), float(q2), law.gains, law.road_relative, float(m.rcp), float(m.dtl),
                        float(m.sws), float(law.J), search)


def active_row_design(vehicle: QuarterCar, road: Road, band: Band, row: Mapping, kind: str, sweep: pd.DataFrame,
                      settings: Mapping, name: str, dtl: float | None = None) -> ActiveDesign:
    """The design of one row of Table 5.1 (``kind="full"``) or 5.2 (``"limited"``), started from the sweep.

    Parameters
    ----------
    vehicle, road, band
        As for :func:`active_design_for_targets`.
    row : mapping
        The published row: ``sws_cm`` and ``dtl_n``.
    kind : {"full", "limited"}
    sweep : DataFrame
        The weight sweep of the same kind (``q1, q2, ok, sws_cm, dtl_n, k1..k4``); the search starts from the
        converged point nearest to the targets (:func:`nearest_sweep_point`), and a limited-state law of the
        "separate" form from that point's gains.
    settings : mapping
        The config's ``active`` section: ``limited_form``, ``alpha``, ``design_tolerance``,
        ``design_diff_step``, ``q_bounds``, ``noise_intensity``, ``gtol``.
    name : str
    dtl : float, optional
        A DTL target other than the printed one (an erratum).

    Returns
    -------
    ActiveDesign
        A limited-state row that cannot be met gives its closest design (``search.met`` False).
    """
    dtl = row["dtl_n"] if dtl is None else dtl
    converged = sweep[sweep["ok"]]
    start = converged.iloc[nearest_sweep_point(converged[["sws_cm", "dtl_n"]], [row["sws_cm"], dtl])]
    form = settings["limited_form"]
    K0 = -start[GAIN_COLUMNS].to_numpy(float) if kind == "limited" and form == "separate" else None
    return active_design_for_targets(vehicle, road, band, row["sws_cm"] / 100.0, dtl,
                                     np.log(start[["q1", "q2"]].to_numpy(float)), kind=kind, form=form, K0=K0,
                                     alpha=settings["alpha"], name=name, rtol=settings["design_tolerance"],
                                     diff_step=settings["design_diff_step"], q_bounds=tuple(settings["q_bounds"]),
                                     noise_intensity=settings["noise_intensity"], gtol=settings["gtol"],
                                     closest=kind == "limited")


def active_design_table(vehicle: QuarterCar, road: Road, band: Band, thesis: pd.DataFrame, kind: str,
                        sweep: pd.DataFrame, settings: Mapping, table: str) -> pd.DataFrame:
    """Table 5.1 or 5.2 by the thesis's method: for each row, the weights whose optimal law meets its SWS and DTL.

    Parameters
    ----------
    vehicle, road, band, kind, sweep, settings
        As for :func:`active_row_design`.
    thesis : DataFrame
        The published table.
    table : str
        Its name (``"table_5_1"``), for the rows' names.

    Returns
    -------
    DataFrame
        :func:`qsusp.search.design_table` of the rows: ``q1, q2, k1..k4, rcp, dtl_n, sws_cm``, the outcome
        columns, ``J`` (the performance index at the noise intensity of the search's Hac road), the misses of
        the targets (%), the published values beside, and ``rcp_gain_pct`` = (thesis - own) / thesis x 100.
    """
    printed = f"Table {'5.1' if kind == 'full' else '5.2'}"

    def solve_row(row):
        clock = time.perf_counter()
        name = f"{table} row {row['group']}{row['no']}"
        try:
            d = active_row_design(vehicle, road, band, row, kind, sweep, settings,
                                  f"{printed} row {row['group']}{row['no']}")
        except InfeasibleDesignError as exc:
            _log.info("%s %s%s: no converged optimal law reaches the row (%s)", table, row["group"], row["no"], exc)
            return weight_family_outcome(
                name, dict.fromkeys(["q1", "q2", *GAIN_COLUMNS], np.nan), np.nan, np.nan, np.nan, False, exc.reason,
                0, time.perf_counter() - clock, {"J": np.nan, "sws_miss_pct": np.nan, "dtl_miss_pct": np.nan},
                status="infeasible")
        miss = 100 * np.expm1(d.search.residual)
        _log.info("%s %s%s: q = (%.4g, %.4g), gains %s, RCP %.4f (thesis %.3f), met %s", table, row["group"],
                  row["no"], d.q1, d.q2, np.round(d.gains), d.rcp, row["rcp"], d.search.met)
        return weight_family_outcome(
            name, {"q1": d.q1, "q2": d.q2, **dict(zip(GAIN_COLUMNS, d.gains))}, d.rcp, d.dtl, d.sws, d.search.met,
            "" if d.search.met else f"no converged optimal law meets both targets; the closest misses SWS by "
            f"{miss[0]:+.2f} % and DTL by {miss[1]:+.2f} %", d.search.evaluations, time.perf_counter() - clock,
            {"J": d.J, "sws_miss_pct": miss[0], "dtl_miss_pct": miss[1]})

    frame = design_table(thesis, solve_row)
    frame["rcp_gain_pct"] = 100 * (frame["rcp_thesis"] - frame["rcp"]) / frame["rcp_thesis"]
    return frame


def active_design_at(vehicle: QuarterCar, road: Road, band: Band, thesis: pd.DataFrame, row: str, sweep: pd.DataFrame,
                     settings: Mapping, sws_cm: float | None = None, dtl_n: float | None = None) -> dict:
    """The full-state design of one published Table 5.1 row at corrected targets, beside the printed values.

    The errata's check of a row: the design for the corrected SWS or DTL shows which printed values belong
    together (Table 5.1 row a3's gains give 862 N, not the printed 826).

    Parameters
    ----------
    vehicle, road, band, sweep, settings
        As for :func:`active_row_design` (``sweep`` the full-state sweep).
    thesis : DataFrame
        Table 5.1 as published.
    row : str
        Group and number, ``"a3"``.
    sws_cm, dtl_n : float, optional
        The corrected targets (the printed ones where not given).

    Returns
    -------
    dict
        ``q1, q2, gains, gains_thesis, rcp, rcp_thesis, dtl_n, sws_cm``; or ``{"unreachable": reason}`` when no
        converged law reaches the targets (another car or road).
    """
    published = thesis[(thesis["group"] == row[0]) & (thesis["no"] == int(row[1:]))].iloc[0]
    targets = published.copy()
    if sws_cm is not None:
        targets["sws_cm"] = sws_cm
    try:
        d = active_row_design(vehicle, road, band, targets, "full", sweep, settings,
                              f"Table 5.1 row {published['group']}{published['no']}", dtl=dtl_n)
    except InfeasibleDesignError as exc:
        _log.warning("%s", exc)
        return {"unreachable": exc.reason}
    return {"q1": d.q1, "q2": d.q2, "gains": d.gains, "gains_thesis": published[GAIN_COLUMNS].to_numpy(float),
            "rcp": d.rcp, "rcp_thesis": published["rcp"], "dtl_n": d.dtl, "sws_cm": 100 * d.sws}
