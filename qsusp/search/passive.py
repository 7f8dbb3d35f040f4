"""Passive systems (chapter 4): the fn or Cs at a working space, and the least-DTL absorber."""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import optimize

from ..errors import InfeasibleDesignError
from ..linear import evaluate
from ..models import three_mass, two_mass
from ..vehicle import damping_coefficient, spring_stiffness

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping, Sequence
    from logging import Logger
    from ..linear import Band
    from ..road import Road
    from ..vehicle import QuarterCar


__all__ = ["solve_scalar", "fn_for_sws", "cs_for_sws", "AbsorberDesign", "optimal_absorber", "absorber_sweep",
           "absorber_start", "absorber_comparison"]


def solve_scalar(residual: Callable, lo: float, hi: float, name: str, xtol: float = 1e-10) -> float:
    """Root of a scalar function on [lo, hi] by Brent's method, with a clear error if it has none.

    Parameters
    ----------
    residual : callable
        x -> float, continuous on [lo, hi].
    lo, hi : float
        Bracket.
    name : str
        System name used in the error.
    xtol : float, optional

    Returns
    -------
    float

    Raises
    ------
    InfeasibleDesignError
        If residual(lo) and residual(hi) have the same sign.
    """
    r_lo, r_hi = residual(lo), residual(hi)
    if np.sign(r_lo) == np.sign(r_hi):
        raise InfeasibleDesignError(
            name, f"target not bracketed on [{lo:.4g}, {hi:.4g}] (residuals {r_lo:.4g}, {r_hi:.4g})")
    return optimize.brentq(residual, lo, hi, xtol=xtol)


def fn_for_sws(vehicle: QuarterCar, gamma: float, sws_target: float, road: Road, band: Band, *,
               fn_range: tuple[float, ...]) -> float:
    """Body natural frequency fn at which the two-mass passive system has a given r.m.s. SWS.

    Parameters
    ----------
    vehicle : QuarterCar
    gamma : float
        Damping ratio, held fixed.
    sws_target : float
        R.m.s. working space, m.
    road : Road
    band : Band
    fn_range : tuple of float
        Search bracket, Hz (config ``passive.fn_bracket_hz``). SWS falls monotonically as fn rises at fixed gamma.

    Returns
    -------
    float
        fn, Hz.
    """
    mb = vehicle.body_mass

    def model(log_fn):
        ks = spring_stiffness(np.exp(log_fn), mb)
        return two_mass(vehicle, ks, damping_coefficient(gamma, ks, mb))

    name = f"{vehicle.name} passive, gamma={gamma:g}, SWS={100 * sws_target:g} cm"
    return float(np.exp(_solve_for_sws(model, sws_target, road, band, np.log(fn_range), name)))


def cs_for_sws(vehicle: QuarterCar, ks: float, sws_target: float, road: Road, band: Band, *,
               cs_range: tuple[float, ...]) -> float:
    """Suspension damping Cs at which the two-mass passive system of stiffness Ks has a given SWS.

    Parameters
    ----------
    vehicle : QuarterCar
    ks : float
        Suspension stiffness, N/m, held fixed.
    sws_target : float
        R.m.s. working space, m.
    road : Road
    band : Band
    cs_range : tuple of float
        Search bracket, N s/m (config ``adjustable.cs_bracket``). SWS falls monotonically as damping rises.

    Returns
    -------
    float
        Cs, N s/m.
    """
    model = lambda log_cs: two_mass(vehicle, ks, np.exp(log_cs))
    name = f"{vehicle.name} passive, Ks={ks:g} N/m, SWS={100 * sws_target:g} cm"
    return float(np.exp(_solve_for_sws(model, sws_target, road, band, np.log(cs_range), name)))


def _solve_for_sws(model_of, sws_target, road, band, bracket, name):
    residual = lambda p: float(np.log(evaluate(model_of(p), road, band).sws / sws_target))
    return solve_scalar(residual, *bracket, name=name)


@dataclass(frozen=True)
class AbsorberDesign:
    """A three-mass design that minimises the r.m.s. dynamic tyre load.

    Attributes
    ----------
    absorber_mass, ks, cs, ka, ca : float
        ma (kg), suspension and absorber stiffness (N/m) and damping (N s/m).
    rcp, dtl, sws : float
        Its performance (sws in m).
    converged : bool
        Whether the simplex search met its tolerance.
    evaluations : int
    """

    absorber_mass: float
    ks: float
    cs: float
    ka: float
    ca: float
    rcp: float
    dtl: float
    sws: float
    converged: bool
    evaluations: int


def optimal_absorber(vehicle: QuarterCar, absorber_mass: float, road: Road, band: Band, start: Sequence[float],
                     sws_target: float | None = None) -> AbsorberDesign:
    """Suspension and absorber parameters of least r.m.s. dynamic tyre load (section 4.3).

    The search runs over the logarithms of the parameters, so every trial is
    physical. Unconstrained, it is a Nelder-Mead simplex (the thesis used NAG's
    simplex): the DTL surface is flat near its minimum and a derivative-free search
    is robust there. With ``sws_target`` it is SLSQP with the equality constraint
    SWS = target, for a comparison at exactly equal working space. A zero
    ``absorber_mass`` is the two-mass system optimised on the same basis (Ks, Cs only).

    Parameters
    ----------
    vehicle : QuarterCar
    absorber_mass : float
        ma, kg (>= 0).
    road : Road
    band : Band
    start : sequence of float
        Initial (Ks, Cs, Ka, Ca); Ka and Ca are ignored when ``absorber_mass`` is 0.
    sws_target : float, optional
        R.m.s. working space constraint, m.

    Returns
    -------
    AbsorberDesign
    """
    has_absorber = absorber_mass > 0
    name = f"{vehicle.name} three-mass, ma={absorber_mass:g} kg"

    def metrics(p):
        ks, cs, ka, ca = (tuple(np.exp(p)) + (0.0, 0.0))[:4]
        model = three_mass(vehicle, ks, cs, absorber_mass, ka, ca, name=name) if has_absorber else \
            two_mass(vehicle, ks, cs, name=name)
        return evaluate(model, road, band, require_stable=False)

    def objective(p):
        dtl = float(metrics(p).dtl)
        return dtl if np.isfinite(dtl) else 1e12

    p0 = np.log(np.asarray(start, dtype=float)[: 4 if has_absorber else 2])
    if sws_target is None:
        result = optimize.minimize(objective, p0, method="Nelder-Mead",
                                   options={"xatol": 1e-7, "fatol": 1e-7, "maxiter": 8000, "maxfev": 16000})
    else:
        constraint = {"type": "eq", "fun": lambda p: np.log(float(metrics(p).sws) / sws_target)}
        result = optimize.minimize(lambda p: objective(p) / 1000.0, p0, method="SLSQP", constraints=[constraint],
                                   options={"ftol": 1e-12, "maxiter": 500})
        if not result.success or abs(constraint["fun"](result.x)) > 1e-6:
            raise InfeasibleDesignError(name, f"no design of SWS {100 * sws_target:g} cm found: {result.message}")
    ks, cs, ka, ca = (tuple(np.exp(result.x)) + (0.0, 0.0))[:4]
    final = metrics(result.x)
    return AbsorberDesign(float(absorber_mass), float(ks), float(cs), float(ka), float(ca),
                          float(final.rcp), float(final.dtl), float(final.sws), bool(result.success), int(result.nfev))


#: Start of the first (two-mass) search of an absorber sweep: fn = 1 Hz with this damping (N s/m). The searches
#: are local: the starts only choose which minimum of the flat DTL surface is followed, and every later search of a
#: sweep starts from the previous design.
FIRST_START_DAMPING = 2000.0
#: Absorber damping of the first absorber's start, as a fraction of its critical damping 2 sqrt(Ka ma) / 2.
FIRST_ABSORBER_DAMPING = 0.2
#: Start of a comparison absorber with no sweep design to start from: Ka / ma (N/m per kg) and Ca (N s/m).
FALLBACK_ABSORBER_RATE, FALLBACK_ABSORBER_DAMPING = 3000.0, 50.0


def absorber_sweep(vehicle: QuarterCar, absorber_ratios: Sequence[float], road: Road, band: Band,
                   log: Logger | None = None) -> list[tuple[float, AbsorberDesign]]:
    """The least-DTL system at each absorber mass ratio ma/mw, each search warm-started from the last.

    The first search (ratio 0, the two-mass system, if given) starts from fn = 1 Hz; the first absorber is tuned
    near the wheel-hop frequency (Ka = ma Kt / mw), lightly damped; every later search starts from the previous
    design, so the sweep follows one branch of minima.

    Parameters
    ----------
    vehicle : QuarterCar
    absorber_ratios : sequence of float
        ma/mw, searched in increasing order.
    road, band
    log : logging.Logger, optional
        Progress lines.

    Returns
    -------
    list of (float, AbsorberDesign)
        (ma/mw, design), in increasing ma/mw.
    """
    start = (4.0 * np.pi**2 * vehicle.body_mass, FIRST_START_DAMPING, 0.0, 0.0)
    designs = []
    for absorber_ratio in sorted(absorber_ratios):
        ma = absorber_ratio * vehicle.wheel_mass
        if ma > 0 and start[2] == 0.0:
            ka = ma * vehicle.tyre_stiffness / vehicle.wheel_mass
            start = (start[0], start[1], ka, FIRST_ABSORBER_DAMPING * np.sqrt(ka * ma))
        design = optimal_absorber(vehicle, ma, road, band, start)
        designs.append((absorber_ratio, design))
        start = (design.ks, design.cs, design.ka, design.ca)
        if log is not None:
            log.info("%s ma/mw=%g: DTL %.2f N, RCP %.4f, SWS %.3f cm", vehicle.name, absorber_ratio, design.dtl,
                     design.rcp, 100 * design.sws)
    return designs


def absorber_start(swept: Sequence[float | None], ks: float, cs: float, absorber_mass: float) -> tuple[float, ...]:
    """Start of a single absorber search: a swept design of the same absorber, else the given two-mass Ks, Cs
    with a moderate absorber.

    Parameters
    ----------
    swept : sequence of float or None
        (Ks, Cs, Ka, Ca) of the sweep's design of this absorber mass, if there is one.
    ks, cs : float
        The two-mass system the absorber is added to.
    absorber_mass : float
        ma, kg.

    Returns
    -------
    tuple of float
        (Ks, Cs, Ka, Ca).
    """
    if swept is not None:
        return tuple(swept)
    return (ks, cs, absorber_mass * FALLBACK_ABSORBER_RATE, FALLBACK_ABSORBER_DAMPING)


def absorber_comparison(vehicle: QuarterCar, base: Mapping, optima: pd.DataFrame, comparison: Mapping,
                        published: Mapping, road: Road, band: Band) -> tuple:
    """Section 4.3's comparison: a two-mass system against the least-DTL absorber system at its working space.

    The absorber system both as the search finds it (its SWS is the thesis's "same" working space) and
    constrained to exactly the target SWS, started from the sweep's design of the same absorber.

    Parameters
    ----------
    vehicle : QuarterCar
        The car of the comparison's mass ratio.
    base : mapping
        The two-mass system compared (a row of Table 4.2: ``rcp, dtl_n, sws_cm, ks, cs``).
    optima : DataFrame
        The absorber sweep (``mass_ratio, absorber_ratio, ks, cs, ka, ca``).
    comparison : mapping
        The config's ``passive.absorber_comparison``: ``mass_ratio``, ``absorber_ratio``, ``sws_cm``.
    published : mapping
        The published gains ``rcp_gain_pct``, ``dtl_gain_pct``.
    road, band

    Returns
    -------
    gain : DataFrame
        The three systems with ``rcp_gain_pct``, ``dtl_gain_pct`` relative to the improved system (the
        convention of Table 4.3) beside the published ones.
    models : list of LinearModel
        The two-mass and the free absorber system, for their responses.
    labels : list of str
    """
    ratio = comparison["absorber_ratio"]
    seed = optima[(optima["mass_ratio"] == comparison["mass_ratio"]) & np.isclose(optima["absorber_ratio"], ratio)]
    ma = ratio * vehicle.wheel_mass
    start = absorber_start(seed[["ks", "cs", "ka", "ca"]].iloc[0] if len(seed) else None, base["ks"], base["cs"], ma)
    free = optimal_absorber(vehicle, ma, road, band, start)
    fixed = optimal_absorber(vehicle, ma, road, band, start, sws_target=comparison["sws_cm"] / 100.0)
    systems = [("two-mass, Table 4.2 system c3", base["rcp"], base["dtl_n"], base["sws_cm"], base["ks"], base["cs"], 0,
                0)]
    for label, d in (("three-mass, least DTL", free),
                     (f"three-mass, least DTL at SWS {comparison['sws_cm']:g} cm", fixed)):
        systems.append((label, d.rcp, d.dtl, 100 * d.sws, d.ks, d.cs, d.ka, d.ca))
    gain = pd.DataFrame(systems, columns=["system", "rcp", "dtl_n", "sws_cm", "ks", "cs", "ka", "ca"])
    gain.insert(1, "absorber_ratio", [0.0, ratio, ratio])
    gain["rcp_gain_pct"] = 100 * (base["rcp"] - gain["rcp"]) / gain["rcp"]
    gain["rcp_gain_pct_thesis"] = [np.nan, published["rcp_gain_pct"], published["rcp_gain_pct"]]
    gain["dtl_gain_pct"] = 100 * (base["dtl_n"] - gain["dtl_n"]) / gain["dtl_n"]
    gain["dtl_gain_pct_thesis"] = [np.nan, published["dtl_gain_pct"], published["dtl_gain_pct"]]
    models = [two_mass(vehicle, base["ks"], base["cs"]), three_mass(vehicle, free.ks, free.cs, ma, free.ka, free.ca)]
    return gain, models, ["two-mass (Table 4.2, c3)", f"three-mass, ma/mw={ratio:g}"]
