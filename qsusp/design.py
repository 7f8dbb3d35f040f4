"""Target searches: the passive designs that meet a working-space target, and optimal absorbers."""

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from .errors import InfeasibleDesignError
from .linear import evaluate
from .models import three_mass, two_mass
from .vehicle import damping_coefficient, spring_stiffness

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


# ---------------------------------------------------------------------------------------------
# Weight searches (chapters 5-7): the performance-index weights whose optimal law meets targets
# ---------------------------------------------------------------------------------------------
from .errors import QsuspError  # noqa: E402  (this section is appended to the module)
from .optimal import law_model, quarter_car_law  # noqa: E402
from .models import two_mass as _two_mass  # noqa: E402

__all__ += ["WeightSearch", "weights_for_targets", "ActiveDesign", "active_law_metrics", "active_design_for_targets",
            "active_sweep"]


@dataclass(frozen=True)
class WeightSearch:
    """Outcome of :func:`weights_for_targets`.

    Attributes
    ----------
    log_weights : ndarray
        Natural logarithms of the weights found.
    values : ndarray
        The metrics at the solution.
    targets : ndarray
    residual : ndarray
        log(values / targets).
    evaluations : int
        Calls of the metric function.
    method : str
        The scipy solver that gave the answer.
    met : bool
        Whether the targets are met (False only for a ``closest=True`` fallback).
    """

    log_weights: np.ndarray
    values: np.ndarray
    targets: np.ndarray
    residual: np.ndarray
    evaluations: int
    method: str
    met: bool = True

    @property
    def weights(self):
        """The weights themselves, exp(log_weights)."""
        return np.exp(self.log_weights)


def weights_for_targets(metrics_of_log_weights, targets, log_w0, name, rtol=1e-6, diff_step=1e-5, bounds=None,
                        closest=False):
    """Weights (in log space) at which an optimal law's metrics equal their targets.

    Solves log(m_i(log w) / t_i) = 0, i = 1..n, for n log-weights: first Powell's hybrid
    method (``scipy.optimize.root``), then, if that fails, a trust-region least-squares
    search (``scipy.optimize.least_squares``, within ``bounds`` if given) from the same
    start. Working in logarithms keeps every weight positive and the equations well scaled.

    Parameters
    ----------
    metrics_of_log_weights : callable
        log_w (ndarray, shape (n,)) -> metrics (array_like, shape (n,), positive), e.g.
        (SWS, DTL) of the optimal law for log(q1, q2). A :class:`qsusp.errors.QsuspError`
        it raises (unstable or unconverged law) counts as a failed trial point.
    targets : array_like, shape (n,)
        Positive target values, in the metric function's units.
    log_w0 : array_like, shape (n,)
        Starting log-weights.
    name : str
        The row or system searched for, used in the error.
    rtol : float, optional
        Largest accepted |log(m_i / t_i)|.
    diff_step : float, optional
        Relative finite-difference step of the Jacobian (the metrics are only as smooth as
        the inner optimisation's tolerance, so this is well above machine precision).
    bounds : (array_like, array_like), optional
        Lower and upper log-weights for the least-squares search and for the closest point.
    closest : bool, optional
        If True, targets that cannot be met return the least-squares closest point (with
        ``met`` False) instead of raising.

    Returns
    -------
    WeightSearch

    Raises
    ------
    InfeasibleDesignError
        If neither solver meets ``rtol`` (and ``closest`` is False), naming ``name`` and the
        closest point found.
    """
    targets = np.asarray(targets, dtype=float)
    log_w0 = np.asarray(log_w0, dtype=float)
    if targets.shape != log_w0.shape or np.any(targets <= 0):
        raise ValueError(f"{name}: need as many positive targets as weights, got {targets}, {log_w0}")
    calls = {"n": 0, "error": None}
    penalty = np.log(1e3)

    def residual(lw):
        calls["n"] += 1
        if not np.all(np.isfinite(lw)):
            return np.full(targets.shape, penalty)
        try:
            values = np.asarray(metrics_of_log_weights(np.asarray(lw, dtype=float)), dtype=float)
        except QsuspError as exc:
            calls["error"] = exc
            return np.full(targets.shape, penalty)
        if values.shape != targets.shape or not np.all(np.isfinite(values) & (values > 0)):
            return np.full(targets.shape, penalty)
        return np.log(values / targets)

    lo, hi = (np.full(targets.shape, -np.inf), np.full(targets.shape, np.inf)) if bounds is None else \
        (np.asarray(bounds[0], dtype=float), np.asarray(bounds[1], dtype=float))
    start = np.clip(log_w0, lo, hi)
    attempts = (
        ("hybr", lambda: optimize.root(residual, start, method="hybr", options={"xtol": 1e-12, "eps": diff_step})),
        ("least_squares", lambda: optimize.least_squares(residual, start, diff_step=diff_step, bounds=(lo, hi),
                                                         xtol=1e-14, ftol=1e-14, gtol=1e-14)),
    )
    best = None
    for method, solve in attempts:
        x = np.asarray(solve().x, dtype=float)
        r = residual(x)
        if np.max(np.abs(r)) <= rtol:
            return WeightSearch(x, targets * np.exp(r), targets, r, calls["n"], method, True)
        inside = np.all((x >= lo) & (x <= hi))
        if inside and (best is None or np.sum(r**2) < np.sum(best[1] ** 2)):
            best = (x, r, method)
    if closest and best is not None and np.all(np.abs(best[1]) < penalty):
        x, r, method = best
        return WeightSearch(x, targets * np.exp(r), targets, r, calls["n"], method, False)
    detail = f"; last error: {calls['error']}" if calls["error"] is not None else ""
    where = f"best log-weights {np.round(best[0], 4)} leave residuals {np.round(best[1], 5)}" if best else \
        "no trial point inside the bounds"
    raise InfeasibleDesignError(name, f"targets {targets} not met: {where}{detail}")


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


def active_law_metrics(vehicle, law, road, band, name="active law"):
    """Frequency-domain Metrics of a :class:`qsusp.optimal.QuarterCarLaw` on the two-mass car."""
    return evaluate(law_model(vehicle, law, name=name), road, band)


def active_design_for_targets(vehicle, road, band, sws_target, dtl_target, log_q0, kind="full",
                              form="separate", K0=None, alpha=None, name="active design", rtol=1e-6,
                              q_bounds=(1e4, 1e14), closest=False):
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
    form : str, optional
        Measurement form of the limited-state law (:data:`qsusp.optimal.MEASUREMENT_FORMS`).
    K0 : array_like, optional
        Starting gain of the limited-state optimisation (u = -K g); each trial warm-starts
        from the previous converged gain.
    alpha : float, optional
        Hac's road constant of the "separate" form (required by it).
    name : str, optional
    rtol : float, optional
        Accepted |log(metric / target)|.
    q_bounds : (float, float), optional
        Range of both weights for the least-squares search and the closest point.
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
        law = quarter_car_law(vehicle, q1, q2, kind, form, start["K"], alpha=alpha, speed=road.speed, name=name)
        if kind == "limited":
            start["K"] = law.K
        return law

    def metrics(log_q):
        m = active_law_metrics(vehicle, law_of(log_q), road, band, name=name)
        return np.array([float(m.sws), float(m.dtl)])

    bounds = (np.log([q_bounds[0]] * 2), np.log([q_bounds[1]] * 2))
    search = weights_for_targets(metrics, [sws_target, dtl_target], log_q0, name, rtol=rtol, bounds=bounds,
                                 closest=closest)
    law = law_of(search.log_weights)
    m = active_law_metrics(vehicle, law, road, band, name=name)
    q1, q2 = search.weights
    return ActiveDesign(float(q1), float(q2), law.gains, law.road_relative, float(m.rcp), float(m.dtl),
                        float(m.sws), float(law.J), search)


def active_sweep(vehicle, road, band, q1_values, q2_values, kind="full", form="separate", alpha=None):
    """Optimal active laws over a grid of weights and their performance (Figs 5.1, 5.2).

    Limited-state searches along each row of constant q1 warm-start from the previous
    converged law of the row (the first from the full-state law of the same weights).
    Weights where the limited-state search has no finite minimiser are marked, not fatal.

    Parameters
    ----------
    vehicle : QuarterCar
    road : Road
        Evaluation road; its speed is also the optimisation's ("separate" form).
    band : Band
    q1_values, q2_values : array_like
        Grid of the weights; q2 is swept fastest, in the order given.
    kind : {"full", "limited"}
    form : str, optional
        Measurement form of limited-state laws.
    alpha : float, optional
        Hac's road constant of the "separate" form (required by it).

    Returns
    -------
    dict of ndarray
        ``q1``, ``q2`` (n1, n2); ``gains`` (n1, n2, 4) printed gains; ``J``; ``ok`` (bool:
        a converged, stable law exists); ``rcp``, ``dtl``, ``sws`` (NaN where not ok);
        ``road_relative`` (bool scalar).
    """
    q1_values, q2_values = np.asarray(q1_values, dtype=float), np.asarray(q2_values, dtype=float)
    shape = (q1_values.size, q2_values.size)
    gains = np.full(shape + (4,), np.nan)
    J = np.full(shape, np.nan)
    for i, q1 in enumerate(q1_values):
        K = None
        for j, q2 in enumerate(q2_values):
            try:
                law = quarter_car_law(vehicle, q1, q2, kind, form, K, alpha=alpha, speed=road.speed)
                K = law.K if kind == "limited" else None
            except QsuspError:
                K = None
                continue
            gains[i, j], J[i, j] = law.gains, law.J
    ok = np.all(np.isfinite(gains), axis=-1)
    road_relative = kind == "full"
    m = evaluate(_two_mass(vehicle, gains=np.where(ok[..., None], gains, 0.0), road_relative=road_relative,
                           name=f"{kind}-state sweep"), road, band, require_stable=False)
    ok &= np.isfinite(m.sws)
    q1, q2 = np.meshgrid(q1_values, q2_values, indexing="ij")
    nan = lambda x: np.where(ok, x, np.nan)
    return {"q1": q1, "q2": q2, "gains": gains, "J": J, "ok": ok, "rcp": nan(m.rcp), "dtl": nan(m.dtl),
            "sws": nan(m.sws), "road_relative": road_relative}
