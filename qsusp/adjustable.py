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

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from .search import cs_for_sws
from .errors import InfeasibleDesignError
from .identification import VEHICLE_PARAMETERS, identify, quarter_car, rounding_sigma
from .linear import Band, evaluate
from .models import two_mass
from .road import Road

__all__ = ["AppendixSetup", "appendix_setup", "DampingSetting", "setting", "best_damping", "limited_damping",
           "switched_stiffness", "StandardDamping", "fit_standard_damping"]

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


def appendix_setup(section, name="appendix vehicle"):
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


def setting(vehicle, ks, cs, road, band, limited=False):
    """Evaluate one (Ks, Cs) setting of the two-mass passive suspension on a road."""
    m = evaluate(two_mass(vehicle, ks, cs, name=f"{vehicle.name} Ks={ks:g} Cs={cs:g}"), road, band)
    return DampingSetting(float(ks), float(cs), float(m.rcp), float(m.dtl), float(m.sws), limited)


def best_damping(vehicle, ks, road, band, output, cs_range):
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


def limited_damping(vehicle, ks, road, band, sws_limit, output, cs_range):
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


def switched_stiffness(vehicle, stiffnesses, road, band, sws_limit, cs_range):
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


def fit_standard_damping(vehicle, ks, road, band, printed, cs_start, fit_floor):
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
