"""Checks of the semi-active simulation (chapter 6): the thesis's printed laws simulated, where the switching lag
sits, the integration step's convergence, the always-on cross-check against the frequency-domain evaluator, and
whether the printed limited-state laws are optima of the limited-state index."""

from __future__ import annotations

from typing import TYPE_CHECKING

import logging
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import semiactive as sa
from .errors import QsuspError
from .io import GAIN_COLUMNS, attach_thesis
from .linear import evaluate
from .optimal import quarter_car_limited_state, stationary_weights

if TYPE_CHECKING:
    from collections.abc import Mapping
    import numpy.typing as npt
    from .linear import Band
    from .road import Road
    from .vehicle import QuarterCar

__all__ = ["SemiActiveChecks", "semiactive_checks"]

_log = logging.getLogger("qsusp.semiactive")


@dataclass(frozen=True)
class SemiActiveChecks:
    """The check tables of :func:`semiactive_checks`.

    Attributes
    ----------
    tables : dict
        Table name (``"table_6_1"``) -> the printed laws simulated with the chosen lag, beside the published values
        and the always-on (active) performance.
    lags : DataFrame
        Per table and lag placement, the mean and worst deviation (%) from the published values.
    convergence : DataFrame
        Per table and Runge-Kutta substeps, the largest change (%) against the finest step, and ``seconds``.
    crosscheck : DataFrame
        Per table and lag, the largest deviation (%) of the always-on simulation from the linear evaluator.
    stationarity : DataFrame
        Per printed limited-state law, the weights closest to making it stationary and the optimum from it.
    """

    tables: dict
    lags: pd.DataFrame
    convergence: pd.DataFrame
    crosscheck: pd.DataFrame
    stationarity: pd.DataFrame


def _deviation_pct(a, b):
    return 100.0 * (np.asarray(a) / np.asarray(b) - 1.0)


def semiactive_checks(vehicle: QuarterCar, published: Mapping, profiles: npt.ArrayLike, sample_rate: float, road: Road,
                      band: Band, section: Mapping, form: str, alpha: float, noise_intensity: float,
                      parent_gtol: float) -> SemiActiveChecks:
    """Every check of the semi-active simulation on the thesis's printed laws.

    Parameters
    ----------
    vehicle : QuarterCar
    published : mapping
        Table name (a key of :data:`qsusp.semiactive.TABLE_FAMILIES`) -> the published table.
    profiles, sample_rate
        The road profiles (:func:`qsusp.semiactive.profile_arrays`).
    road, band
        The road the profiles were synthesised for (of the linear evaluator) and the analysis band.
    section : mapping
        The config's ``semiactive``: :data:`qsusp.semiactive.SIMULATION_KEYS`, ``lags_compared``,
        ``convergence_substeps``.
    form, alpha, noise_intensity : str, float, float
        Measurement form, Hac constant and noise intensity of the limited-state index (config ``active``).
    parent_gtol : float
        Tolerance of the limited-state optimisation from a printed law (config ``semiactive.design.parent_gtol``).

    Returns
    -------
    SemiActiveChecks
    """
    settings = sa.simulation_settings(section, band)

    def run(law, **changed):
        return sa.simulate(vehicle, law, profiles, sample_rate, **{**settings, **changed})

    tables, lag_rows, convergence_rows, cross_rows, stationarity_rows = {}, [], [], [], []
    for name, thesis in published.items():
        family = sa.TABLE_FAMILIES[name]
        law = sa.semiactive_law(thesis[GAIN_COLUMNS].to_numpy(), family, name=name)
        printed = (thesis["rcp"].to_numpy(), thesis["dtl_n"].to_numpy(), thesis["sws_cm"].to_numpy())

        # the chosen lag: the check table
        start = time.perf_counter()
        res = run(law)
        _log.info("%s: %d laws x %d profiles in %.3f s", name, len(thesis), profiles.shape[0],
                  time.perf_counter() - start)
        active = evaluate(sa.always_on_model(vehicle, law, "none", section["time_constant"]), road, band)
        frame = thesis[["group", "no"] + GAIN_COLUMNS].assign(
            rcp=res.metrics.rcp, dtl_n=res.metrics.dtl, sws_cm=res.metrics.sws_cm, off_fraction=res.off_fraction,
            rcp_spread_pct=100 * res.spread.rcp, dtl_spread_pct=100 * res.spread.dtl,
            sws_spread_pct=100 * res.spread.sws, rcp_active=active.rcp, dtl_active_n=active.dtl,
            sws_active_cm=active.sws_cm)
        tables[name] = attach_thesis(frame, thesis, ["group", "no"], ["rcp", "dtl_n", "sws_cm"])

        # where the lag sits: every placement against the published values
        for lag in section["lags_compared"]:
            m = res if lag == section["lag"] else run(law, lag=lag)
            dev = [_deviation_pct(a, b) for a, b in zip((m.metrics.rcp, m.metrics.dtl, m.metrics.sws_cm), printed)]
            worst = np.max(np.abs(dev), axis=0)
            lag_rows.append({"table": name, "lag": lag,
                             "rcp_mean_pct": np.mean(dev[0]), "dtl_mean_pct": np.mean(dev[1]),
                             "sws_mean_pct": np.mean(dev[2]),
                             "rcp_worst_pct": np.max(np.abs(dev[0])), "dtl_worst_pct": np.max(np.abs(dev[1])),
                             "sws_worst_pct": np.max(np.abs(dev[2])),
                             "rows_within_4pct": int(np.sum(worst <= 4.0)), "off_fraction": np.mean(m.off_fraction)})
            _log.info("%s lag %s: worst |dev| %.2f %%", name, lag, np.max(worst))

        # step convergence: every metric against the finest step
        runs = {}
        for sub in section["convergence_substeps"]:
            start = time.perf_counter()
            runs[sub] = (run(law, substeps=sub).metrics, time.perf_counter() - start)
        finest = runs[max(runs)][0]
        for sub, (m, seconds) in runs.items():
            convergence_rows.append({"table": name, "substeps": sub, "step_ms": 1000.0 / (sample_rate * sub),
                                     **{f"{c}_change_pct": np.max(np.abs(_deviation_pct(a, b))) for c, a, b in
                                        (("rcp", m.rcp, finest.rcp), ("dtl", m.dtl, finest.dtl),
                                         ("sws", m.sws, finest.sws))},
                                     "seconds": seconds})

        # a law that never switches off is linear: simulation against the frequency-domain evaluator
        for lag in section["lags_compared"]:
            sim = run(law, lag=lag, switching=False).metrics
            lin = evaluate(sa.always_on_model(vehicle, law, lag, section["time_constant"]), road, band)
            cross_rows.append({"table": name, "lag": lag,
                               **{f"{c}_dev_pct": np.max(np.abs(_deviation_pct(a, b))) for c, a, b in
                                  (("rcp", sim.rcp, lin.rcp), ("dtl", sim.dtl, lin.dtl), ("sws", sim.sws, lin.sws))}})

        # are the printed limited-state laws optima of the limited-state index? (the weights closest to making
        # them stationary, then the optimiser started from the printed law at those weights)
        if family != "full_state":
            stationarity_rows += _stationarity(vehicle, name, thesis, road, form, alpha, noise_intensity, parent_gtol)

    return SemiActiveChecks(tables, pd.DataFrame(lag_rows), pd.DataFrame(convergence_rows), pd.DataFrame(cross_rows),
                            pd.DataFrame(stationarity_rows))


def _stationarity(vehicle, name, thesis, road, form, alpha, noise_intensity, gtol):
    rows = []
    for (_, row), gains in zip(thesis.iterrows(), thesis[GAIN_COLUMNS].to_numpy(dtype=float)):
        q, relative_grad, _ = stationary_weights(vehicle, gains, form, alpha=alpha, speed=road.speed)
        record = {"table": name, "group": row["group"], "no": row["no"], "q1": q[0], "q2": q[1],
                  "relative_grad_max": np.max(np.abs(relative_grad))}
        try:
            law = quarter_car_limited_state(vehicle, *np.abs(q), form, -gains, noise_intensity, alpha=alpha,
                                            speed=road.speed, gtol=gtol)
            record.update(optimum="converged", **{f"optimum_{k}": v for k, v in zip(GAIN_COLUMNS, law.gains)},
                          optimum_gain_ratio=np.max(np.abs(law.gains / gains)))
        except QsuspError as exc:
            record.update(optimum=f"none: {type(exc).__name__}", **{f"optimum_{k}": np.nan for k in GAIN_COLUMNS},
                          optimum_gain_ratio=np.nan)
        rows.append(record)
    return rows
