"""Design searches: the best law of a given structure at a working space and a tyre load.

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

from .linear import Metrics, evaluate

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

    def record(self):
        """A flat dict for a table row (parameters, metrics in the tables' units, outcome)."""
        return {**self.parameters, "rcp": self.rcp, "dtl_n": self.dtl, "sws_cm": 100.0 * self.sws,
                "targets_met": self.targets_met, "status": self.status, "reason": self.reason,
                "on_bound": " ".join(self.on_bound), "start": self.start, "evaluations": self.evaluations,
                "seconds": self.seconds, **self.details}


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
    settings : SLSQPSettings or SurrogateSettings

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
    structure : callable
        X (n, p) -> Metrics of shape (n,), NaN where a design is invalid.
    problems : sequence of DesignProblem
    bounds : Bounds
    settings : SLSQPSettings or SurrogateSettings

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
