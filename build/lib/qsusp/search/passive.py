"""Passive systems (chapter 4): the fn or Cs at a working space, and the least-DTL absorber."""

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..errors import InfeasibleDesignError
from ..linear import evaluate
from ..models import three_mass, two_mass
from ..vehicle import damping_coefficient, spring_stiffness


__all__ = ["solve_scalar", "fn_for_sws", "cs_for_sws", "AbsorberDesign", "optimal_absorber"]


def solve_scalar(residual, lo, hi, name, xtol=1e-10):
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


def fn_for_sws(vehicle, gamma, sws_target, road, band, fn_range=(0.05, 10.0)):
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
    fn_range : tuple of float, optional
        Search bracket, Hz. SWS falls monotonically as fn rises at fixed gamma.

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


def cs_for_sws(vehicle, ks, sws_target, road, band, cs_range=(10.0, 1e5)):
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
    cs_range : tuple of float, optional
        Search bracket, N s/m. SWS falls monotonically as damping rises.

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


def optimal_absorber(vehicle, absorber_mass, road, band, start, sws_target=None):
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
