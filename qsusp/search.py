"""Every design search of qsusp, and the one outcome record of the best designs.

Two families of search live here. The thesis's own target searches: the passive fn or Cs
at a working space (Brent root finds), the least-DTL absorber, and the weight searches of
the active, semi-active and slow-active chapters (the performance-index weights whose
optimal law meets an SWS and a DTL). And the best designs: the least-RCP law of a given
structure at a working space and a tyre load, by constrained optimisation.

A *structure* is a batch evaluator: parameters X (n, p) -> :class:`qsusp.linear.Metrics`
of n designs (NaN where a design is unstable or its simulation diverges). Every design
search of the best-designs tables is the same constrained problem on such a structure,

    minimise RCP(x)   subject to   SWS(x) = SWS target,   DTL(x) <= DTL target,
                                   lower <= x <= upper,

solved by :func:`constrained_design`: a seeded screen of a population around the
starting points (one batched evaluation), then scipy's SLSQP from the best few, with
the objective, both constraints and their central-difference gradients taken from one
batched evaluation of the 2p + 1 point stencil per iterate. The best feasible design is
kept; when none is feasible the least-violating one is returned with the reason.

Every search returns one :class:`DesignOutcome` (design, metrics, ``targets_met``,
``status``, ``reason``, ``evaluations``, ``seconds``) from which the tables are written.
"""

import time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy import optimize

from .errors import InfeasibleDesignError, QsuspError, UnstableSystemError
from .linear import Metrics, evaluate
from .models import three_mass, two_mass
from .optimal import law_model, quarter_car_full_state, quarter_car_law, quarter_car_limited_state
from .slowactive import SlowActiveLaw, optimal_law, slow_active
from .vehicle import damping_coefficient, spring_stiffness

__all__ = [
    "Bounds",
    "Targets",
    "SLSQPSettings",
    "SurrogateSettings",
    "settings_from_config",
    "DesignProblem",
    "DesignOutcome",
    "METHODS",
    "best_designs",
    "dtl_floors",
    "slsqp_designs",
    "surrogate_designs",
    "linear_structure",
    "gain_bounds",
    "corrections_for",
    "table_problems",
    "ensemble_ci_pct",
    "OUTCOME_COLUMNS",
    "weight_family_outcome",
    # the thesis's target searches
    "solve_scalar",
    "fn_for_sws",
    "cs_for_sws",
    "AbsorberDesign",
    "optimal_absorber",
    "WeightSearch",
    "weights_for_targets",
    "ActiveDesign",
    "active_law_metrics",
    "active_design_for_targets",
    "SemiActiveDesign",
    "semiactive_design_start",
    "semiactive_design_for_targets",
    "SlowActiveDesign",
    "slowactive_design_for_targets",
]


@dataclass(frozen=True)
class Bounds:
    """Physical bounds on a design's parameters.

    Attributes
    ----------
    names : tuple of str
        Parameter names, in the order of the parameter vector.
    lower, upper : ndarray, shape (p,)
        Bounds in the parameters' own units (lower < upper).
    """

    names: tuple
    lower: np.ndarray
    upper: np.ndarray

    def __post_init__(self):
        lower, upper = np.asarray(self.lower, dtype=float), np.asarray(self.upper, dtype=float)
        if lower.shape != (len(self.names),) or upper.shape != lower.shape:
            raise ValueError(f"Bounds: need one lower and one upper bound per parameter {self.names}")
        if not np.all(np.isfinite(lower) & np.isfinite(upper) & (lower < upper)):
            raise ValueError(f"Bounds: need finite lower < upper, got {lower}, {upper}")
        object.__setattr__(self, "lower", lower)
        object.__setattr__(self, "upper", upper)

    def contains(self, x):
        """Whether each row of ``x`` (..., p) lies within the bounds."""
        x = np.asarray(x, dtype=float)
        return np.all((x >= self.lower) & (x <= self.upper), axis=-1)

    def active(self, x, rtol):
        """Names of the parameters of ``x`` (p,) within ``rtol`` of the bound range of a bound."""
        near = np.minimum(x - self.lower, self.upper - x) <= rtol * (self.upper - self.lower)
        return tuple(name for name, hit in zip(self.names, near) if hit)


@dataclass(frozen=True)
class Targets:
    """The targets of a design row.

    Attributes
    ----------
    sws : float
        R.m.s. working space to meet, m (an equality).
    dtl : float
        R.m.s. dynamic tyre load not to exceed, N.
    sws_rtol : float
        Accepted |SWS / target - 1|.
    dtl_rtol : float
        Accepted DTL / target - 1.
    """

    sws: float
    dtl: float
    sws_rtol: float
    dtl_rtol: float

    def __post_init__(self):
        if not (self.sws > 0 and self.dtl > 0 and self.sws_rtol >= 0 and self.dtl_rtol >= 0):
            raise ValueError(f"Targets: need positive targets and non-negative tolerances, got {self}")

    def met(self, sws, dtl):
        """Element-wise: both targets met within their tolerances (False for NaN)."""
        sws, dtl = np.asarray(sws, dtype=float), np.asarray(dtl, dtype=float)
        with np.errstate(invalid="ignore"):
            return (np.abs(sws / self.sws - 1.0) <= self.sws_rtol) & (dtl / self.dtl - 1.0 <= self.dtl_rtol)

    def violation(self, sws, dtl):
        """Element-wise |log(SWS / target)| + max(0, log(DTL / target)); +inf for NaN."""
        sws, dtl = np.asarray(sws, dtype=float), np.asarray(dtl, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            v = np.abs(np.log(sws / self.sws)) + np.maximum(0.0, np.log(dtl / self.dtl))
        return np.where(np.isfinite(v), v, np.inf)


@dataclass(frozen=True)
class SLSQPSettings:
    """Settings of :func:`slsqp_designs` (the config's ``best.linear`` block).

    Attributes
    ----------
    population : int
        Seeded random candidates drawn around each start and screened in one batch.
    spread : float
        Standard deviation of the candidates' log-normal factor on each parameter.
    polish : int
        Number of screened candidates (every start first, then the best others) SLSQP starts from.
    fd_step : float
        Central-difference step, as a fraction of each parameter's scale.
    maxiter : int
        SLSQP iterations per start.
    ftol : float
        SLSQP's tolerance on the (normalised) objective.
    seed : int
        Seed of the candidates.
    select_tol : float
        Largest |log(SWS / target)| + max(0, log(DTL / target)) of a design counted as on the
        constraints when the least-RCP design is chosen (far below the acceptance tolerances of
        :class:`Targets`, so no design is better only by using them).
    bound_rtol : float
        A parameter is reported on a bound when within this fraction of its range of it.
    """

    population: int
    spread: float
    polish: int
    fd_step: float
    maxiter: int
    ftol: float
    seed: int
    select_tol: float
    bound_rtol: float


@dataclass(frozen=True)
class SurrogateSettings:
    """Settings of :func:`surrogate_designs` (the config's ``best.semiactive`` block).

    Attributes
    ----------
    iterations : int
        Trust-region iterations.
    samples : int
        Latin-hypercube designs per start and iteration (at least the (p + 1)(p + 2) / 2
        terms of a quadratic in p parameters).
    radius : float
        Initial trust radius, as a fraction of each parameter's scale.
    penalty : float
        Weight of the constraint violation against log RCP when a centre moves.
    seed : int
        Seed of the samples.
    select_tol, bound_rtol : float
        As in :class:`SLSQPSettings`.
    """

    iterations: int
    samples: int
    radius: float
    penalty: float
    seed: int
    select_tol: float
    bound_rtol: float


def settings_from_config(section):
    """The method name and its settings from a config block ``{method: ..., <settings>}``.

    Parameters
    ----------
    section : dict
        ``method`` (a key of :data:`METHODS`) and exactly the fields of its settings class.

    Returns
    -------
    method : str
    settings : SLSQPSettings or SurrogateSettings
    """
    method = section["method"]
    if method not in METHODS:
        raise ValueError(f"design method must be one of {sorted(METHODS)}, got {method!r}")
    kind = METHODS[method][1]
    fields = set(kind.__dataclass_fields__)
    given = set(section) - {"method"}
    if given != fields:
        raise ValueError(f"{method} settings need exactly {sorted(fields)}; missing {sorted(fields - given)}, "
                         f"unknown {sorted(given - fields)}")
    return method, kind(**{name: section[name] for name in fields})


@dataclass(frozen=True)
class DesignProblem:
    """One design row: its name, targets and starting designs.

    Attributes
    ----------
    name : str
    targets : Targets
    starts : ndarray, shape (s, p)
        Starting designs; rows that are not finite or lie outside the bounds are not used.
    start_labels : tuple of str
        A label per start ("published", "weight family", ...).
    """

    name: str
    targets: Targets
    starts: np.ndarray
    start_labels: tuple

    def __post_init__(self):
        starts = np.atleast_2d(np.asarray(self.starts, dtype=float))
        if len(self.start_labels) != len(starts):
            raise ValueError(f"{self.name}: one label per start needed, got {self.start_labels}")
        object.__setattr__(self, "starts", starts)
        object.__setattr__(self, "start_labels", tuple(self.start_labels))

    def usable_starts(self, bounds):
        """(starts, labels, dropped labels): the finite starts within the bounds."""
        ok = np.all(np.isfinite(self.starts), axis=1)
        ok[ok] = bounds.contains(self.starts[ok])
        labels = [label for label, k in zip(self.start_labels, ok) if k]
        dropped = tuple(label for label, k in zip(self.start_labels, ok) if not k)
        if not labels:
            raise ValueError(f"{self.name}: every starting design ({', '.join(dropped)}) is non-finite or lies "
                             f"outside the bounds")
        return self.starts[ok], labels, dropped


@dataclass(frozen=True)
class DesignOutcome:
    """The result of a design search, from which the tables are written.

    Attributes
    ----------
    name : str
        The row or system searched for.
    parameters : dict
        Parameter name -> value of the design (NaN when no design was found).
    rcp, dtl, sws : float
        Its performance (sws in m).
    targets_met : bool
    status : str
        ``"met"``, ``"not met"`` (closest design given) or ``"infeasible"`` (no valid design).
    reason : str
        Why the targets are not met (empty when they are).
    evaluations : int
        Designs evaluated (every member of every batch).
    seconds : float
        Wall time of the search.
    on_bound : tuple of str
        Parameters at a bound.
    start : str
        Label of the starting point the design came from.
    details : dict
        Structure-specific extras (e.g. ensemble confidence intervals).
    """

    name: str
    parameters: dict
    rcp: float
    dtl: float
    sws: float
    targets_met: bool
    status: str
    reason: str
    evaluations: int
    seconds: float
    on_bound: tuple = ()
    start: str = ""
    details: dict = field(default_factory=dict)

    def record(self, timing=True):
        """A flat dict for a table row (parameters, metrics in the tables' units, outcome).

        ``timing`` False leaves out ``seconds``, for tables that must be byte-identical from run to run.
        """
        row = {**self.parameters, "rcp": self.rcp, "dtl_n": self.dtl, "sws_cm": 100.0 * self.sws,
               "targets_met": self.targets_met, "status": self.status, "reason": self.reason,
               "on_bound": " ".join(self.on_bound), "start": self.start, "evaluations": self.evaluations,
               "seconds": self.seconds, **self.details}
        if not timing:
            del row["seconds"]
        return row


#: The outcome columns every design table carries, after the design's parameters and metrics (the best-design
#: tables also ``seconds``; the thesis-method tables leave it out so that reruns give byte-identical tables).
OUTCOME_COLUMNS = ["targets_met", "status", "reason", "on_bound", "start", "evaluations"]


def weight_family_outcome(name, parameters, rcp, dtl, sws, met, reason, evaluations, seconds, details=None,
                          status=None):
    """The outcome record of a thesis-method (weight-family) design, as the tables are written from it.

    Parameters
    ----------
    name : str
    parameters : dict
        The design: weights and gains.
    rcp, dtl, sws : float
        Its performance (sws in m; NaN when no design was found).
    met : bool
        Whether it meets the row's targets.
    reason : str
        Why not (empty when met).
    evaluations : int
        Trial laws or simulations of the search.
    seconds : float
    details : dict, optional
        Search-specific extras (the performance index, the misses, ...).
    status : str, optional
        Overrides "met" / "not met" (e.g. "infeasible": no design at all, "outside family").

    Returns
    -------
    DesignOutcome
    """
    return DesignOutcome(name=name, parameters=dict(parameters), rcp=float(rcp), dtl=float(dtl), sws=float(sws),
                         targets_met=bool(met), status=status or ("met" if met else "not met"), reason=reason,
                         evaluations=int(evaluations), seconds=float(seconds), details=dict(details or {}))


def linear_structure(model_of, road, band):
    """A batch evaluator for linear designs: X (n, p) -> Metrics through the one linear evaluator.

    Parameters
    ----------
    model_of : callable
        X (n, p) -> :class:`qsusp.linear.LinearModel` of batch shape (n,).
    road : Road
    band : Band

    Returns
    -------
    callable
        X -> Metrics of shape (n,), NaN for unstable designs.
    """
    return lambda X: evaluate(model_of(np.asarray(X, dtype=float)), road, band, require_stable=False)


def gain_bounds(names, displacement, velocity):
    """Symmetric bounds |k| <= displacement on the two displacement gains and |k| <= velocity on the two velocity gains.

    Parameters
    ----------
    names : sequence of str, length 4
        Gain names (displacement, displacement, velocity, velocity), e.g. k1..k4.
    displacement, velocity : float
        The limits (N/m and N s/m for an active force law; dimensionless and s for a slow-active
        displacement demand).

    Returns
    -------
    Bounds
    """
    limit = np.array([displacement, displacement, velocity, velocity], dtype=float)
    return Bounds(tuple(names), -limit, limit)


def corrections_for(entries, table):
    """The corrected targets of one table: (group, no) -> {column: value} from the config's list.

    Each entry names its ``table``, its ``row`` as group and number (``"a3"``) and the corrected
    ``sws_cm`` and/or ``dtl_n``.
    """
    return {(e["row"][0], int(e["row"][1:])): {c: float(v) for c, v in e.items() if c not in ("table", "row")}
            for e in entries if e["table"] == table}


def table_problems(thesis, parameters, targets, corrections, weight_family, spread_starts, spread, seed,
                   table="table"):
    """One :class:`DesignProblem` per row of a published design table.

    Each row's targets are its printed SWS (an equality) and DTL (an upper limit), unless
    ``corrections`` replaces a printed value the errata show to be wrong. Its starts are the
    published law of the row, the weight-family design of the row where one met its targets,
    the published laws of the other rows of its group, and ``spread_starts`` seeded
    log-normal perturbations of the published law.

    Parameters
    ----------
    thesis : DataFrame
        The published table: ``group``, ``no``, ``sws_cm``, ``dtl_n`` and the ``parameters`` columns.
    parameters : sequence of str
        The design's parameter columns (e.g. k1..k4).
    targets : callable
        (sws in m, dtl in N) -> :class:`Targets` (fixing the tolerances).
    corrections : dict
        (group, no) -> {column: corrected value} for ``sws_cm`` or ``dtl_n``.
    weight_family : DataFrame or None
        The weight-family designs (``group``, ``no``, ``targets_met`` and the parameter columns).
    spread_starts : int
    spread : float
        Standard deviation of the log-normal factor of the spread starts.
    seed : int
    table : str, optional
        Table name used in the problems' names.

    Returns
    -------
    problems : list of DesignProblem
    notes : list of str
        Per row, which printed target was corrected (empty if none).
    """
    rng = np.random.default_rng(seed)
    family = {} if weight_family is None else {
        (r["group"], int(r["no"])): r for _, r in weight_family.iterrows() if bool(r["targets_met"])}
    problems, notes = [], []
    for i, row in thesis.iterrows():
        key = (row["group"], int(row["no"]))
        fix = corrections.get(key, {})
        sws_cm, dtl_n = fix.get("sws_cm", row["sws_cm"]), fix.get("dtl_n", row["dtl_n"])
        notes.append("; ".join(f"{c} {fix[c]:g} instead of the printed {row[c]:g} (errata)" for c in sorted(fix)))
        published = row[list(parameters)].to_numpy(dtype=float)
        starts, labels = [published], ["published"]
        if key in family:
            starts.append(family[key][list(parameters)].to_numpy(dtype=float))
            labels.append("weight family")
        for j, other in thesis[(thesis["group"] == row["group"]) & (thesis.index != i)].iterrows():
            starts.append(other[list(parameters)].to_numpy(dtype=float))
            labels.append(f"published {other['group']}{other['no']}")
        for k in range(spread_starts):
            starts.append(published * np.exp(spread * rng.standard_normal(published.size)))
            labels.append(f"spread {k + 1}")
        problems.append(DesignProblem(f"{table} row {row['group']}{row['no']}", targets(sws_cm / 100.0, dtl_n),
                                      np.array(starts), tuple(labels)))
    return problems, notes


def ensemble_ci_pct(values, confidence):
    """Half-width of the confidence interval of the mean over ensembles, in per cent of the mean.

    Student's t interval: t_{(1 + confidence)/2, n-1} s / sqrt(n), s the sample standard deviation.

    Parameters
    ----------
    values : array_like, shape (..., n)
        One value per ensemble (n >= 2).
    confidence : float
        e.g. 0.95.

    Returns
    -------
    ndarray, shape (...)
    """
    from scipy import stats

    values = np.asarray(values, dtype=float)
    n = values.shape[-1]
    if n < 2:
        raise ValueError(f"ensemble_ci_pct: need at least two ensembles, got {n}")
    half = stats.t.ppf(0.5 * (1.0 + confidence), n - 1) * np.std(values, axis=-1, ddof=1) / np.sqrt(n)
    return 100.0 * half / np.mean(values, axis=-1)


class _Counter:
    """Wraps a structure: counts the designs it evaluates and returns plain (rcp, dtl, sws) arrays."""

    def __init__(self, structure):
        self.structure = structure
        self.evaluations = 0

    def __call__(self, X):
        X = np.atleast_2d(np.asarray(X, dtype=float))
        self.evaluations += X.shape[0]
        m = self.structure(X)
        return tuple(np.asarray(a, dtype=float).reshape(X.shape[0]) for a in (m.rcp, m.dtl, m.sws))


def _scales(starts, bounds):
    """Per-parameter scale: the largest start magnitude, floored at 1 % of the bound range."""
    return np.maximum(np.max(np.abs(starts), axis=0), 0.01 * (bounds.upper - bounds.lower))


def _select(problem, bounds, candidates, settings, counter, seconds, dropped, note=""):
    """The outcome from every valid design a search evaluated.

    The least RCP among the designs on the constraints (to ``settings.select_tol``), so that no
    design is "better" only by using the acceptance tolerance; failing that, the least-violating
    design, accepted if it is within the tolerances of the targets.
    """
    targets = problem.targets
    details = {"sws_target_cm": 100.0 * targets.sws, "dtl_target_n": targets.dtl,
               "starts_outside_bounds": " ".join(dropped)}
    if not candidates:
        return DesignOutcome(problem.name, dict.fromkeys(bounds.names, np.nan), np.nan, np.nan, np.nan, False,
                             "infeasible", "no starting design or trial design is stable", counter, seconds,
                             details=details)
    X = np.array([c[0] for c in candidates])
    rcp, dtl, sws = (np.array([c[k] for c in candidates]) for k in (1, 2, 3))
    violation = targets.violation(sws, dtl)
    on_constraints = np.flatnonzero(violation <= settings.select_tol)
    i = on_constraints[np.argmin(rcp[on_constraints])] if on_constraints.size else int(np.argmin(violation))
    met = bool(targets.met(sws[i], dtl[i]))
    reason = "" if met else (
        f"no design within the bounds meets SWS {100 * targets.sws:.4g} cm (+-{100 * targets.sws_rtol:g} %) and DTL "
        f"<= {targets.dtl:.4g} N (+{100 * targets.dtl_rtol:g} %): closest SWS {100 * sws[i]:.4g} cm, DTL "
        f"{dtl[i]:.4g} N{note}")
    return DesignOutcome(problem.name, dict(zip(bounds.names, (float(v) for v in X[i]))), float(rcp[i]),
                         float(dtl[i]), float(sws[i]), met, "met" if met else "not met", reason, counter, seconds,
                         on_bound=bounds.active(X[i], settings.bound_rtol), start=candidates[i][4], details=details)


# ---------------------------------------------------------------------------------------------
# SLSQP on smooth structures (the linear systems)


def _population(starts, bounds, scale, settings):
    """The starts and seeded candidates around each (log-normal factors plus a little additive noise), in bounds."""
    rng = np.random.default_rng(settings.seed)
    rows = [starts]
    for x in starts:
        factor = np.exp(settings.spread * rng.standard_normal((settings.population, x.size)))
        jitter = 0.1 * settings.spread * scale * rng.standard_normal((settings.population, x.size))
        rows.append(x * factor + jitter)
    return np.clip(np.concatenate(rows), bounds.lower, bounds.upper)


def _slsqp(evaluate_, x0, bounds, targets, scale, rcp_ref, settings):
    """SLSQP from x0; the objective, constraints and their central differences from one batched stencil."""
    p, h = x0.size, settings.fd_step
    cache, seen = {}, []  # seen: (x, rcp, dtl, sws) of every valid stencil centre

    def stencil(z):
        key = z.tobytes()
        if key not in cache:
            Z = np.vstack([z, z + h * np.eye(p), z - h * np.eye(p)])
            rcp, dtl, sws = evaluate_(np.clip(Z * scale, bounds.lower, bounds.upper))
            with np.errstate(invalid="ignore", divide="ignore"):
                f, c_eq, c_in = rcp / rcp_ref, np.log(sws / targets.sws), np.log(targets.dtl / dtl)
            bad = ~(np.isfinite(f) & np.isfinite(c_eq) & np.isfinite(c_in))
            # an unstable trial: a large objective far from the constraints, so that SLSQP's line search backtracks
            f, c_eq, c_in = np.where(bad, 1e3, f), np.where(bad, 10.0, c_eq), np.where(bad, -10.0, c_in)
            grad = lambda v: (v[1:p + 1] - v[p + 1:]) / (2.0 * h)
            cache.clear()
            cache[key] = (f[0], grad(f), c_eq[0], grad(c_eq), c_in[0], grad(c_in))
            if not bad[0]:
                seen.append((z * scale, rcp[0], dtl[0], sws[0]))
        return cache[key]

    lo, hi = bounds.lower / scale, bounds.upper / scale
    constraints = [{"type": "eq", "fun": lambda z: stencil(z)[2], "jac": lambda z: stencil(z)[3]},
                   {"type": "ineq", "fun": lambda z: stencil(z)[4], "jac": lambda z: stencil(z)[5]}]
    result = optimize.minimize(lambda z: stencil(z)[0], x0 / scale, jac=lambda z: stencil(z)[1], method="SLSQP",
                               bounds=list(zip(lo, hi)), constraints=constraints,
                               options={"maxiter": settings.maxiter, "ftol": settings.ftol})
    stencil(np.clip(result.x, lo, hi))
    return seen, result.message


def slsqp_designs(structure, problems, bounds, settings):
    """Best designs of a smooth structure, one problem after another.

    For each problem: a seeded population around its starts is screened in one batched
    evaluation; SLSQP then runs from each start and from the best screened candidates
    (``settings.polish`` in all), with central-difference gradients from one batched stencil
    of 2p + 1 designs per iterate.

    Parameters
    ----------
    structure : callable
        X (n, p) -> Metrics of shape (n,), NaN where a design is invalid.
    problems : sequence of DesignProblem
    bounds : Bounds
    settings : SLSQPSettings

    Returns
    -------
    list of DesignOutcome
    """
    outcomes = []
    for problem in problems:
        clock = time.perf_counter()
        starts, labels, dropped = problem.usable_starts(bounds)
        counter = _Counter(structure)
        scale = _scales(starts, bounds)
        X = _population(starts, bounds, scale, settings)
        origin = np.concatenate([np.arange(len(starts)), np.repeat(np.arange(len(starts)), settings.population)])
        rcp, dtl, sws = counter(X)
        valid = np.isfinite(rcp) & np.isfinite(dtl) & np.isfinite(sws)
        candidates = [(X[i], rcp[i], dtl[i], sws[i], labels[origin[i]]) for i in np.flatnonzero(valid)]
        messages = []
        if candidates:
            rcp_ref = float(np.min(rcp[valid]))
            merit = np.where(valid, rcp / rcp_ref + 10.0 * problem.targets.violation(sws, dtl), np.inf)
            ranked = [i for i in np.argsort(merit, kind="stable") if np.isfinite(merit[i])]
            own = [i for i in range(len(starts)) if valid[i]]  # every valid start is polished
            for i in list(dict.fromkeys(own + ranked))[: max(settings.polish, len(own))]:
                seen, message = _slsqp(counter, X[i], bounds, problem.targets, scale, rcp_ref, settings)
                candidates += [(x, r, d, s, labels[origin[i]]) for x, r, d, s in seen]
                messages.append(message)
        note = f" (SLSQP: {messages[-1]})" if messages else ""
        outcomes.append(_select(problem, bounds, candidates, settings, counter.evaluations,
                                time.perf_counter() - clock, dropped, note))
    return outcomes


# ---------------------------------------------------------------------------------------------
# Batched trust-region surrogate on noisy, batch-efficient structures (the semi-active simulations)


def _quadratic_features(d):
    """Columns 1, d_i, d_i d_j (i <= j) of a quadratic in d (n, p)."""
    n, p = d.shape
    i, j = np.triu_indices(p)
    return np.hstack([np.ones((n, 1)), d, d[:, i] * d[:, j]])


def _quadratic_gradient(coef, d):
    """Gradient at d (p,) of the quadratic with coefficients ``coef`` in :func:`_quadratic_features` order."""
    p = d.size
    i, j = np.triu_indices(p)
    g = coef[1:p + 1].copy()
    c = coef[p + 1:]
    np.add.at(g, i, c * d[j])
    np.add.at(g, j, c * d[i])
    return g


def _surrogate_step(d, y, targets, lo, hi):
    """Minimise the fitted log RCP subject to the fitted log SWS = target and log DTL <= target, within [lo, hi].

    Parameters
    ----------
    d : ndarray, shape (n, p)
        Sample offsets from the centre in trust-radius units.
    y : ndarray, shape (n, 3)
        log RCP, log SWS, log DTL at the samples.

    Returns
    -------
    ndarray, shape (p,)
        The proposed offset.
    """
    coef = np.linalg.lstsq(_quadratic_features(d), y, rcond=None)[0]
    value = lambda x, k: float(_quadratic_features(x[None, :])[0] @ coef[:, k])
    gradient = lambda x, k: _quadratic_gradient(coef[:, k], x)
    log_sws, log_dtl = np.log(targets.sws), np.log(targets.dtl)
    constraints = [{"type": "eq", "fun": lambda x: value(x, 1) - log_sws, "jac": lambda x: gradient(x, 1)},
                   {"type": "ineq", "fun": lambda x: log_dtl - value(x, 2), "jac": lambda x: -gradient(x, 2)}]
    x0 = np.clip(np.zeros(d.shape[1]), lo, hi)
    result = optimize.minimize(lambda x: value(x, 0), x0, jac=lambda x: gradient(x, 0), method="SLSQP",
                               bounds=list(zip(lo, hi)), constraints=constraints, options={"maxiter": 100})
    return np.clip(result.x, lo, hi)


def surrogate_designs(structure, problems, bounds, settings):
    """Best designs of a batch-efficient structure, every problem and start advanced together.

    A trust-region response-surface method: each start of each problem has a centre and a
    radius; per iteration, ``settings.samples`` seeded Latin-hypercube designs in each
    trust box and the previous proposals are evaluated in ONE call of ``structure``; a
    quadratic in the normalised parameters is fitted by least squares to log RCP, log SWS
    and log DTL (which smooths the simulation's switching noise), and SLSQP solves the
    fitted constrained problem within the box. The centre moves to the best evaluated
    design by log RCP + ``settings.penalty`` x violation; the radius halves when no design
    of the iteration improved on the centre.

    The time of each problem is its share (by designs evaluated) of the joint wall time.

    Parameters
    ----------
    structure, problems, bounds
        As for :func:`slsqp_designs`.
    settings : SurrogateSettings

    Returns
    -------
    list of DesignOutcome
    """
    from scipy.stats import qmc

    clock = time.perf_counter()
    p = len(bounds.names)
    if settings.samples < (p + 1) * (p + 2) // 2:
        raise ValueError(f"surrogate_designs: {settings.samples} samples cannot fit a quadratic in {p} parameters")
    runs = []  # one per (problem, start): problem index, label, scale, centre z, radius, centre merit
    prepared = []
    for k, problem in enumerate(problems):
        starts, labels, dropped = problem.usable_starts(bounds)
        scale = _scales(starts, bounds)
        prepared.append((scale, dropped))
        runs += [dict(problem=k, label=label, scale=scale, z=x / scale, radius=settings.radius, merit=np.inf)
                 for x, label in zip(starts, labels)]
    candidates = [[] for _ in problems]
    evaluations = np.zeros(len(problems), dtype=int)
    sampler = qmc.LatinHypercube(d=p, seed=settings.seed)

    def merit(run, rcp, dtl, sws):
        violation = problems[run["problem"]].targets.violation(sws, dtl)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(np.isfinite(rcp) & (rcp > 0), np.log(rcp) + settings.penalty * violation, np.inf)

    proposals = [np.zeros((0, p)) for _ in runs]
    for iteration in range(settings.iterations + 1):
        unit = 2.0 * sampler.random(settings.samples) - 1.0
        blocks = []
        for run, proposal in zip(runs, proposals):
            offsets = np.vstack([np.zeros((1, p)), proposal, unit]) if iteration < settings.iterations else \
                np.vstack([np.zeros((1, p)), proposal])
            blocks.append(offsets)
        Z = [run["z"] + run["radius"] * offsets for run, offsets in zip(runs, blocks)]
        X = np.vstack([np.clip(z * run["scale"], bounds.lower, bounds.upper) for z, run in zip(Z, runs)])
        m = structure(X)
        rcp, dtl, sws = (np.asarray(a, dtype=float).reshape(-1) for a in (m.rcp, m.dtl, m.sws))
        at = 0
        for r, (run, z) in enumerate(zip(runs, Z)):
            n = len(z)
            x, f, d, s = X[at:at + n], rcp[at:at + n], dtl[at:at + n], sws[at:at + n]
            at += n
            evaluations[run["problem"]] += n
            valid = np.isfinite(f) & np.isfinite(d) & np.isfinite(s)
            candidates[run["problem"]] += [(x[i], f[i], d[i], s[i], run["label"]) for i in np.flatnonzero(valid)]
            score = merit(run, f, d, s)
            best = int(np.argmin(score))
            improved = score[best] < run["merit"] - 1e-12
            if improved:
                run["z"], run["merit"] = x[best] / run["scale"], float(score[best])
            elif iteration > 0:
                run["radius"] *= 0.5
            if iteration == settings.iterations:
                continue
            # fit on this iteration's samples around the (old) centre, propose a step from the new centre
            sample = valid & (f > 0)
            offsets = (x[sample] / run["scale"] - run["z"]) / run["radius"]
            if sample.sum() < (p + 1) * (p + 2) // 2:
                proposals[r] = np.zeros((0, p))
                continue
            y = np.log(np.column_stack([f[sample], s[sample], d[sample]]))
            lo = np.maximum(-1.0, (bounds.lower / run["scale"] - run["z"]) / run["radius"])
            hi = np.minimum(1.0, (bounds.upper / run["scale"] - run["z"]) / run["radius"])
            proposals[r] = _surrogate_step(offsets, y, problems[run["problem"]].targets, lo, hi)[None, :]
    seconds = time.perf_counter() - clock
    total = max(int(evaluations.sum()), 1)
    return [_select(problem, bounds, candidates[k], settings, int(evaluations[k]), seconds * evaluations[k] / total,
                    prepared[k][1])
            for k, problem in enumerate(problems)]


#: Design methods by name: (function (structure, problems, bounds, settings) -> list of DesignOutcome, settings class).
METHODS = {"slsqp": (slsqp_designs, SLSQPSettings), "surrogate": (surrogate_designs, SurrogateSettings)}


def best_designs(structure, problems, bounds, settings, method):
    """Best designs of a structure for each problem, by a method of :data:`METHODS`.

    Parameters
    ----------
    structure : callable
        X (n, p) -> Metrics of shape (n,), NaN where a design is invalid.
    problems : sequence of DesignProblem
    bounds : Bounds
    settings : SLSQPSettings or SurrogateSettings
    method : str
        ``"slsqp"`` for smooth structures (the linear systems), ``"surrogate"`` for batch
        simulations whose metrics carry switching noise (the semi-active systems).

    Returns
    -------
    list of DesignOutcome
    """
    if method not in METHODS:
        raise ValueError(f"best_designs: method must be one of {sorted(METHODS)}, got {method!r}")
    function, kind = METHODS[method]
    if not isinstance(settings, kind):
        raise TypeError(f"best_designs: method {method!r} needs {kind.__name__}, got {type(settings).__name__}")
    return function(structure, problems, bounds, settings)


def dtl_floors(structure, problems, bounds, settings, method):
    """The least DTL each problem's structure reaches at its SWS target (why a row cannot be met).

    The same search on the structure with DTL in the objective's place and no DTL limit:
    minimise DTL subject to SWS = target, within the bounds.

    Parameters
    ----------
    structure, problems, bounds, settings, method
        As for :func:`best_designs`.

    Returns
    -------
    list of DesignOutcome
        The least-DTL design of each problem with its true RCP, DTL and SWS; ``targets_met``
        says whether it meets the SWS target (its DTL limit is not applied).
    """
    def dtl_as_objective(X):
        m = structure(X)
        return Metrics(rcp=m.dtl, dtl=np.full(np.shape(m.dtl), 0.5), sws=m.sws)  # DTL slot: always within 1 N

    relaxed = [DesignProblem(f"{p.name} (least DTL)", Targets(p.targets.sws, 1.0, p.targets.sws_rtol, 0.0), p.starts,
                             p.start_labels) for p in problems]
    floors = best_designs(dtl_as_objective, relaxed, bounds, settings, method)
    X = np.array([[o.parameters[name] for name in bounds.names] for o in floors])
    found = np.all(np.isfinite(X), axis=1)
    true = structure(X[found]) if found.any() else None
    outcomes, k = [], 0
    for o, ok in zip(floors, found):
        if ok:
            o = replace(o, rcp=float(np.asarray(true.rcp)[k]), dtl=float(np.asarray(true.dtl)[k]),
                        sws=float(np.asarray(true.sws)[k]))
            k += 1
        outcomes.append(o)
    return outcomes

# =============================================================================================
# The thesis's target searches
# =============================================================================================

# ---------------------------------------------------------------------------------------------
# Passive systems (chapter 4): the fn or Cs at a working space, and the least-DTL absorber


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


# ---------------------------------------------------------------------------------------------
# Semi-active weight searches (chapter 6): the parent active law whose semi-active version meets an SWS and a DTL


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


def semiactive_design_start(log_q, sws, dtl, sws_target, dtl_target):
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
    nearest = int(np.argmin(np.sum((points - target) ** 2, axis=1)))
    start = LinearNDInterpolator(points, log_q)(target[None, :])[0]
    if np.all(np.isfinite(start)):
        return start, True, nearest
    return np.asarray(log_q, dtype=float)[nearest], False, nearest


def semiactive_design_for_targets(vehicle, family, profiles, sample_rate, sws_target, dtl_target, log_q0, *, speed,
                       form="separate", alpha=None, K0=None, gtol=1e-6, rtol=1e-3, diff_step=1e-3,
                       name="semi-active design",
                       **simulation):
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
    form, alpha : optional
        Limited-state measurement form and Hac's road constant (required by the "separate" form).
    K0 : array_like, optional
        Starting gain of the first limited-state optimisation (u = -K g).
    gtol : float, optional
        Convergence tolerance of each limited-state optimisation.
    rtol, diff_step : float, optional
        Accepted |log(metric / target)| and the relative finite-difference step.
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
    from . import semiactive as sa  # the compiled simulator, imported only where a semi-active search runs

    if family not in sa.FAMILIES:
        raise ValueError(f"semiactive_design_for_targets: family must be one of {sa.FAMILIES}, got {family!r}")
    warm = {"K": None if K0 is None else np.asarray(K0, dtype=float)}

    def parent(log_q):
        q1, q2 = np.exp(log_q)
        try:
            if family == "full_state":
                return quarter_car_full_state(vehicle, q1, q2, name=name)
            law = quarter_car_limited_state(vehicle, q1, q2, form, warm["K"], alpha=alpha, speed=speed, gtol=gtol,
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


# ---------------------------------------------------------------------------------------------
# Slow-active weight searches (chapter 7)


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


def slowactive_design_for_targets(vehicle, ks, cs, fc, sws_target, dtl_target, road, band, road_rate, log_q1_lines,
                       log_q2_scan, q3=1.0, noise_intensity=1.0, control_weight=1.0, name=None, **options):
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
    q3 : float, optional
        Fixed weight on the body force.
    noise_intensity, control_weight : float, optional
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
    lines = _sws_lines(trials, log_q1_lines, log_q2_scan, targets, name)
    ok = np.isfinite(lines[:, 1])
    if not np.any(ok):
        raise InfeasibleDesignError(name, f"SWS target not met on any line of log q1 in {list(log_q1_lines)}")
    valid = lines[ok]
    solutions = _dtl_crossings(trials, valid, targets, name)
    if solutions:
        log_w = min(solutions, key=lambda s: s[0])[1]
    else:
        log_w = valid[int(np.argmin(np.abs(np.log(valid[:, 3] / dtl_target)))), :2]
    trials.last_gains = None
    law = trials.law_at(log_w)
    m = evaluate(slow_active(vehicle, ks, cs, law.gains, fc, name=name), road, band)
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
        m = evaluate(slow_active(self.vehicle, self.ks, self.cs, law.gains, self.fc, name=self.name), self.road,
                     self.band)
        return np.array([float(m.sws), float(m.dtl), float(m.rcp)])


def _sws_lines(trials, log_q1_lines, log_q2_scan, targets, name):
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
                                        f"{name} (SWS only, log q1={log_q1:g})")
        except InfeasibleDesignError:
            lines.append([log_q1, np.nan, np.nan, np.nan, np.nan])
            continue
        log_q2 = float(found.log_weights[0])
        sws, dtl, rcp = trials.metrics_of([log_q1, log_q2])
        lines.append([log_q1, log_q2, rcp, dtl, sws])
    return np.array(lines)


def _dtl_crossings(trials, valid, targets, name):
    """Stage 2 of :func:`slowactive_design_for_targets`: two-equation root finds where the DTL of the SWS-meeting laws
    crosses its target between adjacent lines; (RCP, log-weights) of each solution."""
    solutions = []
    excess = np.log(valid[:, 3] / targets[1])
    for i in np.flatnonzero(np.sign(excess[:-1]) != np.sign(excess[1:])):
        w = excess[i] / (excess[i] - excess[i + 1])
        start = (1 - w) * valid[i, :2] + w * valid[i + 1, :2]
        try:
            search = weights_for_targets(lambda lw: trials.metrics_of(lw)[:2], targets, start, name)
        except InfeasibleDesignError:
            continue
        solutions.append((trials.metrics_of(search.log_weights)[2], search.log_weights))
    return solutions
