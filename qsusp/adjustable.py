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
from .identification import VEHICLE_PARAMETERS, quarter_car
from .linear import Band, evaluate
from .models import two_mass
from .road import Road

__all__ = ["AppendixSetup", "appendix_setup", "DampingSetting", "setting", "best_damping", "limited_damping",
           "switched_stiffness"]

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
    """

    vehicle: object
    band: Band
    roads: dict
    sws_limit: float


def appendix_setup(section, name="appendix vehicle"):
    """Build the appendix study from the ``adjustable`` section of the workflow configuration.

    Parameters
    ----------
    section : dict
        With ``vehicle`` (the four :data:`qsusp.identification.VEHICLE_PARAMETERS`), ``band``
        (``f_min, f_max, df``), ``exponent``, ``conditions`` (name -> ``roughness, speed``) and
        ``sws_limit_cm``.
    name : str, optional

    Returns
    -------
    AppendixSetup
    """
    vehicle = quarter_car([section["vehicle"][n] for n in VEHICLE_PARAMETERS], name=name)
    roads = {c: Road(v["roughness"], section["exponent"], v["speed"]) for c, v in section["conditions"].items()}
    return AppendixSetup(vehicle, Band(**section["band"]), roads, section["sws_limit_cm"] / 100.0)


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


def best_damping(vehicle, ks, road, band, output="rcp", cs_range=(20.0, 2.0e4)):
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
    cs_range : tuple of float, optional
        Search interval, N s/m.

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


def limited_damping(vehicle, ks, road, band, sws_limit, output="rcp", cs_range=(20.0, 2.0e4)):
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
    cs_range : tuple of float, optional

    Returns
    -------
    DampingSetting
    """
    best = best_damping(vehicle, ks, road, band, output, cs_range)
    if best.sws <= sws_limit:
        return best
    cs = cs_for_sws(vehicle, ks, sws_limit, road, band, cs_range=(best.cs, cs_range[1]))
    return setting(vehicle, ks, cs, road, band, limited=True)


def switched_stiffness(vehicle, stiffnesses, road, band, sws_limit, cs_range=(20.0, 2.0e4)):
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
    cs_range : tuple of float, optional

    Returns
    -------
    DampingSetting
    """
    options = [limited_damping(vehicle, ks, road, band, sws_limit, "rcp", cs_range) for ks in stiffnesses]
    return min(options, key=lambda s: s.rcp)
