"""Adjustable passive suspensions (thesis appendix): damping settings and switching strategies.

A passive two-mass suspension whose damping (and, stepwise, stiffness) can be changed to
suit the road. For a road spectrum of one slope the r.m.s. responses scale with
sqrt(B1 U^(n1-1)), so the damping that is best for comfort or for tyre load at a given
stiffness does not depend on the road; the road only decides whether that setting stays
within the working space available. Where it does not, the best comfort within the
working space is obtained by raising the damping until the working space is just used
(the r.m.s. working space falls and the RCP rises monotonically with damping beyond the
comfort optimum), which is what the appendix recommends.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import optimize

from .search import cs_for_sws
from .errors import InfeasibleDesignError
from .io import attach_thesis
from .identification import VEHICLE_PARAMETERS, identify, quarter_car, rounding_sigma
from .linear import Band, evaluate
from .models import two_mass
from .road import Road

if TYPE_CHECKING:
    from collections.abc import Mapping, Sequence
    from logging import Logger
    from .vehicle import QuarterCar

__all__ = ["AppendixSetup", "appendix_setup", "DampingSetting", "setting", "best_damping", "limited_damping",
           "switched_stiffness", "StandardDamping", "fit_standard_damping", "AppendixTables", "appendix_tables"]

_OUTPUTS = {"rcp": 0, "dtl": 1, "sws": 2}


@dataclass(frozen=True)
class AppendixSetup:
    """The appendix study: vehicle, analysis band, road conditions and working-space limit.

    Attributes
    ----------
    vehicle : QuarterCar
    band : Band
    roads : dict
        Condition name -> Road.
    sws_limit : float
        R.m.s. working space available, m.
    cs_bracket : (float, float)
        Bracket of the root finds of the damping that uses the working-space limit, N s/m.
    damping_interval : (float, float)
        Interval of the searches for the best damping, N s/m (an optimum on its end is refused).
    """

    vehicle: object
    band: Band
    roads: dict
    sws_limit: float
    cs_bracket: tuple
    damping_interval: tuple


def appendix_setup(section: dict, name: str = "appendix vehicle") -> AppendixSetup:
    """Build the appendix study from the ``adjustable`` section of the workflow configuration.

    Parameters
    ----------
    section : dict
        With ``vehicle`` (the four :data:`qsusp.identification.VEHICLE_PARAMETERS`), ``band``
        (``f_min, f_max, df``), ``exponent``, ``conditions`` (name -> ``roughness, speed``) and
        ``sws_limit_cm``, ``cs_bracket`` and ``damping_interval``.
    name : str, optional

    Returns
    -------
    AppendixSetup
    """
    vehicle = quarter_car([section["vehicle"][n] for n in VEHICLE_PARAMETERS], name=name)
    roads = {c: Road(v["roughness"], section["exponent"], v["speed"]) for c, v in section["conditions"].items()}
    return AppendixSetup(vehicle, Band(**section["band"]), roads, section["sws_limit_cm"] / 100.0,
                         tuple(section["cs_bracket"]), tuple(section["damping_interval"]))


@dataclass(frozen=True)
class DampingSetting:
    """A stiffness/damping setting and its performance on one road.

    Attributes
    ----------
    ks, cs : float
        Suspension stiffness (N/m) and damping (N s/m).
    rcp, dtl, sws : float
        Ride comfort parameter, r.m.s. tyre load (N), r.m.s. working space (m).
    limited : bool
        True when the damping was raised above the unconstrained optimum to keep the
        working space within its limit.
    """

    ks: float
    cs: float
    rcp: float
    dtl: float
    sws: float
    limited: bool = False

    @property
    def sws_cm(self):
        return 100.0 * self.sws


def setting(vehicle: "QuarterCar", ks: float, cs: float, road: Road, band: Band, limited: bool = False) -> "DampingSetting":
    """Evaluate one (Ks, Cs) setting of the two-mass passive suspension on a road.

    Parameters
    ----------
    vehicle : QuarterCar
    ks : float
        Suspension stiffness, N/m.
    cs : float
        Suspension damping, N s/m.
    road : Road
    band : Band
    limited : bool, optional
        Recorded with the setting: whether the working-space limit chose it.

    Returns
    -------
    DampingSetting
    """
    m = evaluate(two_mass(vehicle, ks, cs, name=f"{vehicle.name} Ks={ks:g} Cs={cs:g}"), road, band)
    return DampingSetting(float(ks), float(cs), float(m.rcp), float(m.dtl), float(m.sws), limited)


def best_damping(vehicle: QuarterCar, ks: float, road: Road, band: Band, output: str,
                 cs_range: tuple[float, ...]) -> DampingSetting:
    """Damping that minimises the r.m.s. RCP or DTL at a fixed stiffness.

    A bounded scalar search over log Cs (the r.m.s. values are smooth and unimodal in
    Cs at fixed Ks for the quarter car).

    Parameters
    ----------
    vehicle : QuarterCar
    ks : float
        Suspension stiffness, N/m.
    road : Road
    band : Band
    output : {"rcp", "dtl"}
        The quantity to minimise.
    cs_range : tuple of float
        Search interval, N s/m (:attr:`AppendixSetup.damping_interval`).

    Returns
    -------
    DampingSetting

    Raises
    ------
    InfeasibleDesignError
        If the optimum sits on an end of ``cs_range`` (no interior minimum).
    """
    if output not in ("rcp", "dtl"):
        raise ValueError(f"best_damping: output must be 'rcp' or 'dtl', got {output!r}")
    index = _OUTPUTS[output]

    def objective(log_cs):
        m = evaluate(two_mass(vehicle, ks, np.exp(log_cs)), road, band)
        return float((m.rcp, m.dtl)[index])

    lo, hi = np.log(cs_range)
    result = optimize.minimize_scalar(objective, bounds=(lo, hi), method="bounded", options={"xatol": 1e-7})
    if min(result.x - lo, hi - result.x) < 1e-3:
        raise InfeasibleDesignError(f"{vehicle.name} Ks={ks:g} N/m",
                                    f"least {output} lies on the damping search limit {np.exp(result.x):.4g} N s/m")
    return setting(vehicle, ks, float(np.exp(result.x)), road, band)


def limited_damping(vehicle: QuarterCar, ks: float, road: Road, band: Band, sws_limit: float, output: str,
                    cs_range: tuple[float, ...]) -> DampingSetting:
    """The best setting of the damping at fixed stiffness within a working-space limit.

    The unconstrained optimum of ``output`` if its r.m.s. working space is within
    ``sws_limit``, else the damping that uses exactly ``sws_limit``.

    Parameters
    ----------
    vehicle : QuarterCar
    ks : float
    road : Road
    band : Band
    sws_limit : float
        Largest acceptable r.m.s. working space, m.
    output : {"rcp", "dtl"}
    cs_range : tuple of float
        Search interval of the best damping; its upper end also bounds the damping that uses the limit.

    Returns
    -------
    DampingSetting
    """
    best = best_damping(vehicle, ks, road, band, output, cs_range)
    if best.sws <= sws_limit:
        return best
    cs = cs_for_sws(vehicle, ks, sws_limit, road, band, cs_range=(best.cs, cs_range[1]))
    return setting(vehicle, ks, cs, road, band, limited=True)


def switched_stiffness(vehicle: QuarterCar, stiffnesses: Sequence[float], road: Road, band: Band, sws_limit: float,
                       cs_range: tuple[float, ...]) -> DampingSetting:
    """Best comfort on a road when the stiffness can be switched among a few values.

    For each available stiffness the damping is set by :func:`limited_damping`; the
    setting of least RCP is returned.

    Parameters
    ----------
    vehicle : QuarterCar
    stiffnesses : sequence of float
        The stiffnesses available, N/m.
    road : Road
    band : Band
    sws_limit : float
        Largest acceptable r.m.s. working space, m.
    cs_range : tuple of float
        As for :func:`limited_damping`.

    Returns
    -------
    DampingSetting
    """
    options = [limited_damping(vehicle, ks, road, band, sws_limit, "rcp", cs_range) for ks in stiffnesses]
    return min(options, key=lambda s: s.rcp)


#: Decimals printed in Table A.2's rcp, dtl_n and sws_cm columns (the rounding a fit to it must allow).
TABLE_A_2_DECIMALS = (4, 0, 3)


@dataclass(frozen=True)
class StandardDamping:
    """The standard vehicle's damping fitted to its printed row of Table A.2.

    Attributes
    ----------
    cs, std_error : float
        Fitted damping and its standard error, N s/m.
    residual_pct : ndarray, shape (3,)
        Misfit of RCP, DTL and SWS at the fit, % of the printed values.
    """

    cs: float
    std_error: float
    residual_pct: np.ndarray


def fit_standard_damping(vehicle: QuarterCar, ks: float, road: Road, band: Band, printed: Mapping, cs_start: float,
                         fit_floor: float) -> StandardDamping:
    """The damping of a printed passive system (Ks known) that reproduces its printed RCP, DTL and SWS.

    A weighted least-squares fit in the logarithms of the three values, each weighted by its rounding to the
    printed decimals (:data:`TABLE_A_2_DECIMALS`) and a relative model uncertainty ``fit_floor``
    (:func:`qsusp.identification.rounding_sigma`).

    Parameters
    ----------
    vehicle : QuarterCar
    ks : float
        Its stiffness, N/m.
    road, band
        The condition its row was printed for.
    printed : mapping
        ``rcp``, ``dtl_n``, ``sws_cm`` of the printed row.
    cs_start : float
        Starting damping, N s/m (config ``adjustable.standard.cs_start``).
    fit_floor : float
        Relative model uncertainty (config ``adjustable.standard.fit_floor``).

    Returns
    -------
    StandardDamping
    """
    observed = np.array([printed["rcp"], printed["dtl_n"], printed["sws_cm"] / 100.0])
    sigma = rounding_sigma([printed["rcp"], printed["dtl_n"], printed["sws_cm"]], list(TABLE_A_2_DECIMALS), fit_floor)

    def residual(values):
        s = setting(vehicle, ks, values[0], road, band)
        return np.log(np.array([s.rcp, s.dtl, s.sws]) / observed) / sigma

    fit = identify(residual, [cs_start], ["cs"])
    return StandardDamping(float(fit.values[0]), float(fit.std_errors[0]), 100 * np.expm1(fit.residuals * sigma))


@dataclass(frozen=True)
class AppendixTables:
    """The appendix's tables (:func:`appendix_tables`).

    Attributes
    ----------
    table_a_1 : DataFrame
        For each printed Ks, the Cs that uses the working-space limit, its RCP and DTL, beside the printed ones.
    table_a_2 : DataFrame
        The best system of each condition and the standard vehicle under every condition.
    best_damping : DataFrame
        The comfort-best and tyre-load-best damping of each switchable stiffness (Fig A.8's optima).
    strategy : DataFrame
        Under each condition: the standard setting, adjustable damping, switched stiffness (and a wider range).
    standard : StandardDamping
        The standard vehicle's fitted damping.
    summary : dict
        The standard fit and the largest adjustable damping relative to the standard's.
    """

    table_a_1: pd.DataFrame
    table_a_2: pd.DataFrame
    best_damping: pd.DataFrame
    strategy: pd.DataFrame
    standard: StandardDamping
    summary: dict


def _fn_gamma(ks, cs, body_mass):
    return np.sqrt(ks / body_mass) / (2 * np.pi), cs / (2 * np.sqrt(ks * body_mass))


def appendix_tables(setup: AppendixSetup, section: Mapping, a1: pd.DataFrame, a2: pd.DataFrame,
                    printed_best: pd.DataFrame, printed_ratios: pd.DataFrame,
                    log: Logger | None = None) -> AppendixTables:
    """Tables A.1 and A.2, the standard vehicle's damping, Fig A.8's optima and the adjustment strategies.

    Parameters
    ----------
    setup : AppendixSetup
    section : mapping
        The config's ``adjustable``: ``standard`` (``ks``, ``condition``, ``cs_start``, ``fit_floor``),
        ``systems`` (name -> [group, no] of Table A.1), ``switch_stiffnesses``, ``wide_stiffnesses``,
        ``vehicle`` and ``band`` (reported).
    a1, a2 : DataFrame
        Tables A.1 and A.2 as published.
    printed_best : DataFrame
        The printed best damping of Fig A.8 (``ks, criterion, cs, sws_cm``).
    printed_ratios : DataFrame
        The printed RCP ratios of the strategies (``condition, strategy, rcp_ratio``).
    log : logging.Logger, optional

    Returns
    -------
    AppendixTables
    """
    vehicle, band, roads, limit, interval = (setup.vehicle, setup.band, setup.roads, setup.sws_limit,
                                             setup.damping_interval)
    mb = vehicle.body_mass

    # Table A.1: for each printed Ks, the Cs giving the working-space limit, and its RCP and DTL.
    rows = []
    for group, no, ks in zip(a1["group"], a1["no"], a1["ks"]):
        cs = cs_for_sws(vehicle, ks, limit, roads[group], band, cs_range=setup.cs_bracket)
        s = setting(vehicle, ks, cs, roads[group], band)
        fn, gamma = _fn_gamma(ks, cs, mb)
        rows.append({"group": group, "no": int(no), "rcp": s.rcp, "dtl_n": s.dtl, "ks": ks, "cs": cs,
                     "sws_cm": s.sws_cm, "fn_hz": fn, "gamma": gamma})
    table_a_1 = pd.DataFrame(rows)

    # The standard vehicle: Ks from the text, Cs fitted to its printed row of Table A.2 under its condition.
    standard = section["standard"]
    std_ks, std_condition = standard["ks"], standard["condition"]
    printed = a2[(a2["system"] == "standard") & (a2["condition"] == std_condition)].iloc[0]
    fit = fit_standard_damping(vehicle, std_ks, roads[std_condition], band, printed, standard["cs_start"],
                               standard["fit_floor"])
    std_cs = fit.cs
    if log is not None:
        log.info("standard damping %.1f +- %.1f", std_cs, fit.std_error)

    # Table A.2: the best system of each condition, and the standard vehicle, under every condition.
    # rows in the published table's order (the config's mapping is compared by value, its keys sorted), then any
    # system the thesis does not list
    printed_order = list(dict.fromkeys(a2["system"]))
    names = sorted(section["systems"], key=lambda n: printed_order.index(n) if n in printed_order else len(printed_order))
    systems = {name: tuple(table_a_1[(table_a_1["group"] == section["systems"][name][0])
                                     & (table_a_1["no"] == section["systems"][name][1])][["ks", "cs"]].iloc[0])
               for name in names}
    systems["standard"] = (std_ks, std_cs)
    rows = []
    for name, (ks, cs) in systems.items():
        for condition, road in roads.items():
            s = setting(vehicle, ks, cs, road, band)
            rows.append({"system": name, "condition": condition, "rcp": s.rcp, "dtl_n": s.dtl, "sws_cm": s.sws_cm,
                         "ks": ks, "cs": cs, "exceeds_limit": bool(s.sws > limit * (1 + 1e-6))})
    table_a_2 = attach_thesis(pd.DataFrame(rows), a2, ["system", "condition"], ["rcp", "dtl_n", "sws_cm"])
    table_a_2 = table_a_2.merge(a2[["system", "condition", "flagged"]].rename(columns={"flagged": "exceeds_limit_thesis"}),
                                on=["system", "condition"], how="left")

    # Fig A.8 optima: comfort-best and tyre-load-best damping of each switchable stiffness (road-independent).
    first = next(iter(roads))
    thesis_best = printed_best.set_index(["ks", "criterion"])
    rows = []
    for ks in section["switch_stiffnesses"]:
        for output in ("rcp", "dtl"):
            b = best_damping(vehicle, ks, roads[first], band, output, interval)
            published = thesis_best.loc[(ks, output)] if (ks, output) in thesis_best.index else \
                {"cs": np.nan, "sws_cm": np.nan}
            rows.append({"ks": ks, "criterion": output, "cs": b.cs, "cs_thesis": published["cs"],
                         "gamma": _fn_gamma(ks, b.cs, mb)[1], "rcp": b.rcp, "dtl_n": b.dtl, "sws_cm": b.sws_cm,
                         "sws_cm_thesis": published["sws_cm"], "condition": first})
    best = pd.DataFrame(rows)

    # Strategies under each condition: fixed standard, adjustable damping at the standard stiffness, switched stiffness.
    ratio_thesis = printed_ratios.set_index(["condition", "strategy"])["rcp_ratio"]
    rows = []
    for condition, road in roads.items():
        std = setting(vehicle, std_ks, std_cs, road, band)
        strategies = {"standard": std,
                      "adjustable damping": limited_damping(vehicle, std_ks, road, band, limit, "rcp", interval),
                      "switched stiffness": switched_stiffness(vehicle, section["switch_stiffnesses"], road, band,
                                                               limit, interval),
                      "switched stiffness (wide range)": switched_stiffness(vehicle, section["wide_stiffnesses"],
                                                                            road, band, limit, interval)}
        for name, s in strategies.items():
            rows.append({"condition": condition, "strategy": name, "ks": s.ks, "cs": s.cs, "rcp": s.rcp,
                         "dtl_n": s.dtl, "sws_cm": s.sws_cm, "sws_limited": s.limited, "rcp_ratio": s.rcp / std.rcp,
                         "rcp_ratio_thesis": ratio_thesis.get((condition, name), np.nan),
                         "cs_over_standard": s.cs / std_cs})
    strategy = pd.DataFrame(rows)
    summary = {"standard_cs": std_cs, "standard_cs_std_error": fit.std_error,
               "standard_fit_residual_pct": fit.residual_pct,
               "standard_ks": std_ks, "standard_condition": std_condition,
               "standard_gamma": _fn_gamma(std_ks, std_cs, mb)[1],
               "max_adjustable_cs_over_standard": float(strategy[strategy["strategy"] == "adjustable damping"]
                                                        ["cs_over_standard"].max()),
               "vehicle": section["vehicle"], "band": section["band"]}
    return AppendixTables(table_a_1, table_a_2, best, strategy, fit, summary)
